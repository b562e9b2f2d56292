#!/usr/bin/env bash
# cases/soilColumn2D through the real chain, coarse (dp = 0.05 m, 60 x 20 soil particles in the
# case's 3 m box, 0.2 s of settling (soilDamping) and 1 s at rest, twice (without and with bed
# friction), about 25 s on one core):
# sphGenerate, sphSolve with its in-run `column` points probe, sphToVTK; then
# cases/soilColumn2D/stressError.sh on the probe: sigma_yy against -rho g d and
# sigma_xx/sigma_yy against K0 = nu/(1 - nu) at every probe point deeper than 2 dp, within the
# case's target of 3 % (cases/soilColumn2D/README.md; measured: 0.93 % and 0.30 %), and
# |U| <= 1e-5 m/s over the last half of the run (no drift: 1e-6 m/s measured).
# Usage: soilColumn2D.sh SOURCE_DIR BINARY_DIR
me=soilColumn2D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp        0.05;/' "$c/system/generateDict"
sed -i 's/^writeInterval .*/writeInterval 0.5;/' "$c/system/controlDict"
run_chain 1.2
bash "$c/stressError.sh" "$c" 3 0.05 1e-5 || fail "geostatic stress or rest outside the target"
# Again in a box with Coulomb bed friction of 30 degrees on every wall (one patch, corners
# included): friction must hold a column at rest as it is (measured 0.94 % and 0.18 %, |U|
# 2e-7 m/s; a bed traction from the soil's averaged slip once let its bed layer chatter at
# 2 cm/s, K0 22 % off).
give_walls_friction 30
run_chain 1.2
bash "$c/stressError.sh" "$c" 3 0.05 1e-5 || fail "with bed friction: geostatic stress or rest outside the target"
echo "soilColumn2D: ok"
