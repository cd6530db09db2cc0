#!/usr/bin/env bash
# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (all of them), and the tests of the
# threaded code (worker, Monte Carlo, placement, formation optimizer) under ThreadSanitizer. Core,
# command line and tests only: no GL, so Mesa's own leaks do not count.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${WAYMARK_JOBS:-$(nproc)}"
configure() {
  # -O1 with line tables only: quick to build, still readable stack traces.
  cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DWAYMARK_SANITIZE="$2" -DWAYMARK_UNITY=ON \
    -DWAYMARK_BUILD_UI=OFF -DWAYMARK_BUILD_BENCHMARKS=OFF >/dev/null
}
# The coverage test runs 200,000 episodes of plain arithmetic: a statistics check, not a memory one, and
# minutes under ASan. The same code paths run under ASan in every other Monte Carlo test.
# The packaging tests build a .deb and run the set-up script: nothing of ours for a sanitizer to see.
slow_statistics='MonteCarloConfidence.(EpisodeIntervalCoversTheTrueValue|AutoStopsEarly|TheRunGuarantee)|MonteCarloRepair.TheRunGuarantee|LinearGaussian.SampleCovarianceMatchesApriori|packaging_|setup_'
echo "sanitizers: ASan + UBSan, all unit tests but the slow statistics" >&2
configure build-address address
cmake --build build-address -j"$jobs" --target waymark_tests waymark_cli_tests waymark
LSAN_OPTIONS=suppressions=$PWD/packaging/lsan.supp ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-address --output-on-failure -j"$jobs" -E "$slow_statistics|_NOT_BUILT"

echo "sanitizers: TSan, the threaded code" >&2
configure build-thread thread
cmake --build build-thread -j"$jobs" --target waymark_thread_tests
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/packaging/tsan.supp" \
  build-thread/tests/waymark_thread_tests --gtest_filter='-MonteCarloConfidence.*' 
