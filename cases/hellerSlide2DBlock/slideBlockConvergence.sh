#!/usr/bin/env bash
# Heller's slide as a dry block on the 45 degree ramp (24 degrees of bed friction, released at
# 3.25 m/s; tests/walls/BedFrictionCoulombTest.cpp, hellerBlock): its centroid's acceleration
# within 2 % of Coulomb's g (sin a - tan d cos a) = 3.85 m/s^2 at dp 0.01 and 0.005 (the unit
# test in the suite takes dp 0.02), the two within 2 % of each other, the bed's normal force
# within 2 % of M g cos a. A disabled unit test (about 4.5 min on one core), run by Allrun.
# Usage: slideBlockConvergence.sh [BUILD_DIR]   (default: the checkout's build/)
set -euo pipefail
build=${1:-$(cd "$(dirname "$0")/../.." && pwd)/build}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
"$build/tests/unitTests" --gtest_also_run_disabled_tests \
  --gtest_filter='BedFrictionCoulomb.DISABLED_HellerSlideBlockConvergesWithResolution'
