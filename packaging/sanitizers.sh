#!/usr/bin/env bash
# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer and under ThreadSanitizer
# (core, command line and tests; no GL, so Mesa's own leaks do not count).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${WAYMARK_JOBS:-$(nproc)}"
for s in address thread; do
  dir="build-$s"
  echo "sanitizers: $s" >&2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWAYMARK_SANITIZE="$s" -DWAYMARK_BUILD_UI=OFF \
    -DWAYMARK_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$dir" -j"$jobs" --target waymark_tests waymark
  ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
    ctest --test-dir "$dir" --output-on-failure -j"$jobs"
done
