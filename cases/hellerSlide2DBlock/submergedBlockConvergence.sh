#!/usr/bin/env bash
# Heller's block fully under water and saturated (porous coupling, pores filled) on its
# frictional bed at dp 0.01 (the unit tests in the suite take dp 0.02;
# tests/walls/BedFrictionSubmergedTest.cpp): the bed's normal force at rest on a level bed
# within 3 % of the buoyant weight, and sliding at 45 degrees the bed's friction within 2 % of
# tan(24) times its normal force. A disabled unit test (about 50 s on one core).
# Usage: submergedBlockConvergence.sh [BUILD_DIR]   (default: the checkout's build/)
set -euo pipefail
build=${1:-$(cd "$(dirname "$0")/../.." && pwd)/build}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
"$build/tests/unitTests" --gtest_also_run_disabled_tests \
  --gtest_filter='BedFrictionSubmerged.DISABLED_ASaturatedBlockAtDp001'
