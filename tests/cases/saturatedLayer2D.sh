#!/usr/bin/env bash
# cases/saturatedLayer2D through the real chain (dp = 0.01 m as the case: 200 gravel, 200 pore
# water, 400 open water particles, 0.2 s of settling and 0.1 s free, about 20 s on one core):
# sphGenerate fills the porous gravel's pores (saturated yes, waterLevel), sphSolve with its
# in-run probes, sphToVTK; then cases/saturatedLayer2D/layerCheck.sh: the grains' sigma'_yy
# within 10 % of Terzaghi's buoyant weight (measured 0.82 %), the pore pressure within 3 % of
# hydrostatic (1.26 %), the surface within dp/2 (0.03 mm) -- the bounds of
# PorousFlowBuiNguyen2017.ASaturatedLayerSettlesOnItsBuoyantWeight.
# Usage: saturatedLayer2D.sh SOURCE_DIR BINARY_DIR
me=saturatedLayer2D
. "$1/tests/tools/validationCase.sh"
run_chain 0.3
grep -q "gravel pores *water *200 " "$c/log.sphGenerate" || fail "no pore water line: $(cat "$c/log.sphGenerate")"
bash "$c/layerCheck.sh" "$c" 10 3 0.01 > "$c/check.log" || fail "$(cat "$c/check.log")"
echo "saturatedLayer2D: ok"
cat "$c/check.log"
