#!/usr/bin/env bash
# cases/submergedSoil2D through the real chain, coarse (dp = 0.04 m, 25 x 10 soil and 25 x 10
# water particles, 0.2 s of settling and 1 s at rest, about 10 s on one core): sphGenerate,
# sphSolve with its in-run probes, sphToVTK; then cases/submergedSoil2D/interfaceCheck.sh
# (cases/submergedSoil2D/README.md): the soil's sigma_yy against rho_w g H_w + rho_s g d and the
# water's pressure against rho_w g d within 3 % (below 2 dp from the surface), the interface flat to dp/10 and neither phase
# inside the other (0 %, the bound 0.5 %).
# Usage: submergedSoil2D.sh SOURCE_DIR BINARY_DIR
me=submergedSoil2D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp        0.04;/' "$c/system/generateDict"
sed -i 's/^writeInterval .*/writeInterval 0.6;/' "$c/system/controlDict"
run_chain 1.2
bash "$c/interfaceCheck.sh" "$c" 3 0.04 0.5 > "$c/check.log" || fail "$(cat "$c/check.log")"
echo "submergedSoil2D: ok"
cat "$c/check.log"
