// main() of waymark_thread_tests. Under ThreadSanitizer oneTBB runs on the calling thread alone: libtbb.so
// is not instrumented, so its internal hand-overs would be reported as races; what TSan checks here is our
// own threads (the editor's worker, cancellation, publication). Thread-count independence of the TBB
// loops is tested in the normal build.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <memory>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
#if defined(__SANITIZE_THREAD__)
  tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
#endif
  return RUN_ALL_TESTS();
}
