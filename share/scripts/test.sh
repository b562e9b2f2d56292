#!/usr/bin/env bash
# README command (2): install, build, and run the whole test suite (unit and case tests),
# then the unit tests again under AddressSanitizer and UndefinedBehaviorSanitizer.
# Idempotent: the build folders are configured once and then only rebuilt where sources
# changed. share/docs/reliability.md.
#
#   build/       Release: every test (ctest), unit and case tests
#   build-asan/  RelWithDebInfo, -DSPH_SANITIZE=ON: the unit tests only (unitTests, in gtest shards); the
#                case tests run hours-long tools on coarse cases and are left to build/
#
# Environment: SPH_BUILD_DIR (default build), SPH_ASAN_BUILD_DIR (default build-asan),
# SPH_SANITIZE_TESTS=0 to skip the sanitizer pass.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bash "$top/share/scripts/setup.sh"
jobs=$(nproc)
build=${SPH_BUILD_DIR:-$top/build}
status=0
# ctest runs $jobs tests at once, each with OpenMP threads on every core: threads that wait
# by spinning would steal the cores from each other (a 10x slower suite); waiting threads
# sleep instead. A user's own setting wins.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
(cd "$build" && ctest --output-on-failure -j"$jobs") || status=$?

if [ "${SPH_SANITIZE_TESTS:-1}" != 0 ]; then
  asan=${SPH_ASAN_BUILD_DIR:-$top/build-asan}
  echo "test: unit tests under AddressSanitizer + UndefinedBehaviorSanitizer in $asan"
  if [ ! -f "$asan/CMakeCache.txt" ]; then
    cmake -S "$top" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPH_SANITIZE=ON >/dev/null
  fi
  cmake --build "$asan" -j"$jobs" --target unitTests
  # Any report fails the test: UBSan stops at the first finding (it would only print
  # otherwise); ASan always stops; LeakSanitizer reports at exit. No suppressions are needed:
  # ASan does not instrument libgomp, and the OpenMP runtime's thread pool is reachable at
  # exit, so it is not a leak (only ThreadSanitizer needs an OpenMP built for it).
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:check_initialization_order=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
  # One OpenMP thread a shard, a shard a core (ASan slows the physics tests 5x; it does not
  # look for races, so more threads would add nothing).
  export OMP_NUM_THREADS=${SPH_ASAN_THREADS:-1}
  # The long physics runs (20-120 s each under ASan) step through the code paths of shorter
  # tests that run here (the friction bed, the soil column, the moving tank, the water column,
  # the porous layer, the walls' no-penetration condition, on by default in every soil case;
  # the slide body's exact reductions, ProbeSelection's distributed functions), so they are
  # left to the Release pass: the CI stays under 30 minutes.
  long='Simulation.HydrostaticColumnKeepsItsBottomPressure:Simulation.ImpulsivelyStartedNoSlipFloor*'
  long+=':Simulation.AnAcceleratingTank*:Simulation.WaterInATankMovingAtConstantVelocity*'
  long+=':SoilColumn.GeostaticStressHoldsAtRest:PorousFlowBuiNguyen2017.ASaturatedLayer*'
  long+=':PorousFlowBuiNguyen2017.AWaterTable*:BedFrictionCoulomb.HellerSlideBlock*'
  long+=':BedFrictionCoulomb.ANearlySmoothBed*:BedFrictionCoulomb.BlockStays*'
  long+=':BedFrictionCoulomb.BlockSlides*:BedFrictionCoulomb.GranularMass*'
  long+=':BedFrictionSubmerged.ASaturatedBlockAtRest*:BedFrictionSubmerged.ASaturatedBlockSlides*'
  long+=':WallNoPenetration.SoilAtTheApex*:SlideBody.PartsReducedGiveTheWholeBodysBits'
  # The unit tests in $jobs processes (gtest's shards), not one a test as ctest starts them: an
  # instrumented process takes longer to start than most tests take to run
  # (share/docs/reliability.md). A shard stops at the first report; its log says where.
  shards=()
  for ((k = 0; k < jobs; ++k)); do
    (cd "$asan/tests" && GTEST_TOTAL_SHARDS=$jobs GTEST_SHARD_INDEX=$k ./unitTests \
      --gtest_filter="-$long" --gtest_brief=1 --gtest_color=no >"$asan/unitTests.shard$k.log" 2>&1) &
    shards+=($!)
  done
  for ((k = 0; k < jobs; ++k)); do
    if wait "${shards[$k]}"; then
      grep -E '^\[(==========|  PASSED  )\]' "$asan/unitTests.shard$k.log" | sed "s/^/shard $k: /"
    else
      status=1
      echo "test: the sanitizer pass's shard $k of $jobs failed ($asan/unitTests.shard$k.log):"
      tail -n 60 "$asan/unitTests.shard$k.log"
    fi
  done
fi
exit $status
