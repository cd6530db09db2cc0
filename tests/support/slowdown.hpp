#pragma once
// How much slower this build runs than a plain Release build: latency bounds in tests scale with it
// (sanitizer builds are checked for correctness, not speed).
namespace waymark::test_support {
#if defined(__SANITIZE_THREAD__)
inline constexpr double slowdown = 20.0;
#elif defined(__SANITIZE_ADDRESS__)
inline constexpr double slowdown = 5.0;
#else
inline constexpr double slowdown = 1.0;
#endif
}  // namespace waymark::test_support
