#!/usr/bin/env bash
# cases/faceToFace2D (the reference paper's Test 1b) through the real chain, coarse (dp = 0.5 m,
# the paper's other spacing: 20 x 16 particles a phase, 4 s, about 7 s on one core):
# sphGenerate, sphSolve with its in-run probes, sphToVTK. The paper gives figures, not
# numbers: the run must stay stable to the end, the phases must meet (each front at least 10 m
# from its own face by t = 4 s; measured 19.6 m for the water and 25.9 m for the soil's
# foremost particle, thrown over the water), and at most 15 % of either phase inside the
# other at every sample (the impact mixes more than Test 1a: measured 5.3 % and 9.4 %).
# Usage: faceToFace2D.sh SOURCE_DIR BINARY_DIR
me=faceToFace2D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp        0.5;/' "$c/system/generateDict"
sed -i 's/^writeInterval .*/writeInterval 2;/' "$c/system/controlDict"
run_chain 4
check_blocks_meet 0.15 10
echo "faceToFace2D: ok ($mix)"
