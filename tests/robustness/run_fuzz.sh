#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, ASan + UBSan) and runs each for SECONDS (default 60), seeded
# from the example projects and tests/fuzz/corpus. Fails on any crash, leak, timeout or sanitizer report;
# the crashing input is left in build-fuzz/artifacts/ (add it as a regression test).
#   bash tests/robustness/run_fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-60}"
shift || true
build=build-fuzz
cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWAYMARK_FUZZ=ON \
  -DWAYMARK_BUILD_UI=OFF -DWAYMARK_BUILD_TESTS=OFF -DWAYMARK_BUILD_BENCHMARKS=OFF >/dev/null
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_project_loader fuzz_survey_csv fuzz_floorplan fuzz_cli fuzz_lif_layout fuzz_ros_map fuzz_label_formats)
cmake --build "$build" -j"${WAYMARK_JOBS:-2}" --target "${targets[@]}"
mkdir -p "$build/artifacts"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  case "$t" in
    fuzz_project_loader) cp projects/*.json tests/fuzz/regressions/project_loader_* "$corpus/" ;;
    fuzz_survey_csv) cp tests/fuzz/corpus/survey_csv/* $(ls tests/fuzz/regressions/survey_csv_* 2>/dev/null) "$corpus/" ;;
    fuzz_floorplan) cp tests/fuzz/corpus/floorplan/* tests/fuzz/regressions/floorplan_* "$corpus/" ;;
    fuzz_cli) cp tests/fuzz/corpus/cli/* "$corpus/" ;;
    fuzz_lif_layout) cp tests/fuzz/corpus/lif/* $(ls tests/fuzz/regressions/lif_* 2>/dev/null) "$corpus/" ;;
    fuzz_ros_map) cp tests/fuzz/corpus/ros_map/* $(ls tests/fuzz/regressions/ros_map_* 2>/dev/null) "$corpus/" ;;
    fuzz_label_formats) cp tests/fuzz/corpus/label_formats/* tests/fuzz/regressions/label_formats_* "$corpus/" ;;
  esac
  echo "fuzz: $t for ${seconds}s" >&2
  # packaging/lsan.supp: the third-party leaks we know of (fontconfig caches, assimp's OBJ importer).
  if ! LSAN_OPTIONS="suppressions=$PWD/packaging/lsan.supp" "$build/tests/fuzz/$t" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len="${WAYMARK_FUZZ_MAX_LEN:-65536}" -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" 2> "$build/$t.log"; then
    echo "fuzz: $t FAILED (see $build/$t.log and $build/artifacts/)" >&2
    tail -30 "$build/$t.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/$t.log" | tail -2 >&2
  fi
done
exit $status
