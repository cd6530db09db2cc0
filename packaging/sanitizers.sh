#!/usr/bin/env bash
# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (all of them), and the tests of the
# threaded code (worker, Monte Carlo, placement, formation optimizer) under ThreadSanitizer. Core,
# command line and tests only: no GL, so Mesa's own leaks do not count.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${WAYMARK_JOBS:-$(nproc)}"
# Each phase says when it starts (seconds since the script began), so that a slow CI run shows where.
phase() { echo "sanitizers: $* (at ${SECONDS} s)" >&2; }
configure() {
  # Ninja for a new folder, as in setup.sh: it compiles a layer while the one below still links.
  local generator=()
  if [ ! -f "$1/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
  # -O1 with line tables only: quick to build, still readable stack traces.
  cmake -S . -B "$1" "${generator[@]}" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DWAYMARK_SANITIZE="$2" \
    -DWAYMARK_UNITY=ON -DWAYMARK_BUILD_UI=OFF -DWAYMARK_BUILD_BENCHMARKS=OFF >/dev/null
}
# The coverage test runs 200,000 episodes of plain arithmetic: a statistics check, not a memory one, and
# minutes under ASan. The same code paths run under ASan in every other Monte Carlo test.
# The packaging tests build a .deb and run the set-up script: nothing of ours for a sanitizer to see.
# The areas' whole-command runs (place, then validate with missions on the AMR sites) are the real loop over
# thousands of lanes and episodes, minutes under ASan (CI went past 30 minutes); their code runs under ASan in
# the unit tests of areas, missions and placement.
slow_statistics='MonteCarloConfidence.(EpisodeIntervalCoversTheTrueValue|AutoStopsEarly|TheRunGuarantee)|ControlVariate.IntervalCoversTheTruthOverSeeds|MonteCarloRepair.TheRunGuarantee|LinearGaussian.SampleCovarianceMatchesApriori|ValidateCli.(OutsideMissionsMeetOnTheAmrExamples|PlaceValidateDrivesTheAreasMissions)|Layout.CliCorridorsBecomeAreasOnRequest|packaging_|setup_'
# Whole-site runs that take 15 s to 110 s each under ASan (measured on 2 cores, 2026-12-25: together 470 of
# the phase's 755 test-seconds; CI went past 30 minutes again). The code each one runs is exercised under
# ASan by the smaller tests beside it: MinVisible's and Placement's on the T1-T5 sites, PlaceExtend.Says...,
# MonteCarloReuse's on T1, one of the centre's sheet tests (NoTwoLabelsOverlapOnAnySheet builds every sheet),
# the warehouse's scenes, occluder and compare tests.
slow_sites='MinVisible.PlacementKeepsThreeInViewAtEveryStep|Placement.GreedyHoldsBeatsBaselinesAndTableI|PlaceExtend.KeepsEveryMarkerAndAddsWhereTheChangedSiteFails|MonteCarloReuse.AnEveryRouteRunGoesOnForTheUndecidedRoute|DistributionCentreSheet.(ThePdfHoldsEverySheet|TextStaysInsideTheFrameAndItsBlock|NoMarkerLabelIsCutByTheFrame|TheScaleBarIsBesideTheDrawing|EachSheetGivesItsOwnScaleAndWhyHeightsAreMissing|TilesAtALegibleScaleWithAnOverview)|ValidateCli.TheRunGuaranteeDecidesTheExitCode|PlacementAtScale.WarehouseResultIsValidAndIndependentOfThreads|SceneBuild.EveryExampleBuildsWithAllLayers|OccluderIndex.CollinearPiecesBecomeOneEdge|CompareCli.EveryValidPlanCarriesPMcPRunAndTheirVerdicts|PlanSheet.AnAreasPlanShowsItsCoverageLegendAndCountsAreas'
phase "ASan + UBSan: build"
configure build-address address
cmake --build build-address -j"$jobs" --target waymark_tests waymark_cli_tests waymark
phase "ASan + UBSan: all unit tests but the slow statistics and whole sites"
LSAN_OPTIONS=suppressions=$PWD/packaging/lsan.supp ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-address --output-on-failure -j"$jobs" -E "$slow_statistics|$slow_sites|_NOT_BUILT"

phase "TSan: build"
configure build-thread thread
cmake --build build-thread -j"$jobs" --target waymark_thread_tests
# Table I places 15 tasks (a minute under TSan) on one thread: oneTBB runs on the caller here
# (thread_tests_main.cpp), so it shares nothing the placement tests beside it do not. The shards run
# side by side.
phase "TSan: the threaded code, in $jobs shards"
pids=()
for ((shard = 0; shard < jobs; ++shard)); do
  GTEST_TOTAL_SHARDS=$jobs GTEST_SHARD_INDEX=$shard \
    TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$PWD/packaging/tsan.supp" \
    build-thread/tests/waymark_thread_tests \
    --gtest_filter='-MonteCarloConfidence.*:Placement.GreedyHoldsBeatsBaselinesAndTableI' \
    >"build-thread/shard-$shard.log" 2>&1 &
  pids+=($!)
done
failed=0
for ((shard = 0; shard < jobs; ++shard)); do
  if ! wait "${pids[$shard]}"; then
    failed=1
    echo "sanitizers: TSan shard $shard failed:" >&2
    cat "build-thread/shard-$shard.log" >&2
  fi
  grep -E "^\[  (PASSED|FAILED) " "build-thread/shard-$shard.log" | sed "s/^/shard $shard: /" >&2 || true
done
[ "$failed" -eq 0 ] || exit 1
phase "done"
