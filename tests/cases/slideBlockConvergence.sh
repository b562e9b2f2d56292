#!/usr/bin/env bash
# Heller's slide as a dry block on the 45 degree ramp (24 degrees of bed friction, released at
# 3.25 m/s; tests/walls/BedFrictionCoulombTest.cpp, hellerBlock): its centroid's acceleration
# within 2 % of Coulomb's g (sin a - tan d cos a) = 3.85 m/s^2 at dp 0.01 and 0.005 (the unit
# test takes dp 0.02), the two within 2 % of each other, the bed's normal force within 2 % of
# M g cos a. A disabled unit test (minutes on one core), run here in the Release build.
# Usage: slideBlockConvergence.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
export OMP_NUM_THREADS=1
"$2/tests/unitTests" --gtest_also_run_disabled_tests \
  --gtest_filter='BedFrictionCoulomb.DISABLED_HellerSlideBlockConvergesWithResolution'
