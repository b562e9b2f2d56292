#!/usr/bin/env bash
# cases/soilColumn3D through the real chain, coarse (dp = 0.2 m: 15 x 15 x 5 soil particles in
# the case's 3 m x 3 m box, walls 3 dp thick; 0.2 s of settling and 1 s at rest, about 10 s on
# one core, run twice: without and with bed friction): sphGenerate, sphSolve with its in-run
# `column` points probe, sphToVTK; then
# cases/soilColumn2D/stressError.sh on the probe (sigma_zz against -rho g d, sigma_xx/sigma_zz
# against K0 at every probe point deeper than 2 dp) within the case's target of 3 %
# (cases/soilColumn3D/README.md), and |U| <= 5e-3 m/s over the last half of the run (1e-3 measured: at this dp, 5 layers deep,
# the column's velocities grow from 3e-5 to 5e-4 m/s over the 1 s at rest; at the case's dp
# they stay near 1e-5). The 3D soil path (full stress tensor, 3D walls) has no other test of
# a whole run.
# Usage: soilColumn3D.sh SOURCE_DIR BINARY_DIR
me=soilColumn3D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp        0.2;/' "$c/system/generateDict"
sed -i 's/^t = .*/t = 0.6;/' "$c/geometry/soilColumn3D.geo"
sed -i 's/^writeInterval .*/writeInterval 0.6;/' "$c/system/controlDict"
# The probe points within one dp of the floor lie below the first row of particle centres
# (z = dp / 2 = 0.1 m): the Shepard average there extrapolates. At the case's dp they do not.
sed -i 's/ (1.5 1.5 0.15) (1.5 1.5 0.05));/);/' "$c/system/controlDict"
grep -q "(1.5 1.5 0.25));" "$c/system/controlDict" || fail "the probe points are not the case's"
run_chain 1.2
bash "$1/cases/soilColumn2D/stressError.sh" "$c" 3 0.2 5e-3 || fail "geostatic stress or rest outside the target"
# Again in a box with Coulomb bed friction of 30 degrees on every wall (one patch, edges and
# corners included): measured 1.97 % and 0.89 %, |U| 1.8e-4 m/s (a bed traction from the
# soil's averaged slip once gave 60 % and 20 %).
give_walls_friction 30
run_chain 1.2
bash "$1/cases/soilColumn2D/stressError.sh" "$c" 3 0.2 5e-3 || fail "with bed friction: geostatic stress or rest outside the target"
echo "soilColumn3D: ok"
