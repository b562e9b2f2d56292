#!/usr/bin/env bash
# cases/soilColumn2D through the real chain, coarse (dp = 0.05 m, 20 x 20 soil particles, 0.2 s
# of settling (soilDamping) and 1 s at rest, about 6 s on one core): sphGenerate, sphSolve with its in-run `column` points
# probe, sphToVTK; then cases/soilColumn2D/stressError.sh on the probe: sigma_yy against
# -rho g d and sigma_xx/sigma_yy against K0 = nu/(1 - nu) at every probe point deeper than
# 2 dp, and |U| <= 1e-4 m/s over the last half of the run (no drift: 4e-6 m/s measured; 1.1e-3
# m/s was the column's elastic ringing before the settling phase). The VALIDATION.md target is 3 %; at this dp the
# settled column's worst point is 6.1 % (K0 ratio at d = 0.15 m = 3 dp, within a kernel support
# of the surface; sigma_yy 0.7 %), so this test guards 7 %. At the case's own dp (0.02 m) the
# same is 0.7 % at d = 0.15 m and 7.6 % at d = 0.05 m (cases/soilColumn2D/README.md).
# Usage: soilColumn2D.sh SOURCE_DIR BINARY_DIR
me=soilColumn2D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp        0.05;/' "$c/system/generateDict"
sed -i 's/^writeInterval .*/writeInterval 0.5;/' "$c/system/controlDict"
run_chain 1.2
bash "$c/stressError.sh" "$c" 7 0.05 1e-4 || fail "geostatic stress or rest above the regression bound"
echo "soilColumn2D: ok"
