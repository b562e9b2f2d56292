#!/usr/bin/env bash
# cases/columnCollapse2D through the real chain, coarse (dp = 0.005 m, 40 x 20 particles, to
# t = 0.65 s, about 30 s on one core): sphGenerate, sphSolve with its in-run slideProfile probe,
# sphToVTK; then cases/columnCollapse2D/deposit.sh against the experiment's final surface
# (reference/BuiEtAl2008-surface.csv, digitized): run-out within 10 % (the case's target,
# README.md; 0.397 m against 0.396 m measured at this dp), final height within 5 % of 0.1 m.
# At the case's own dp 0.0025 m the run-out is longer (README.md).
# Usage: columnCollapse2D.sh SOURCE_DIR BINARY_DIR
me=columnCollapse2D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp        0.005;/' "$c/system/generateDict"
sed -i 's/^endTime .*/endTime       0.65;/; s/^writeInterval .*/writeInterval 0.325;/' "$c/system/controlDict"
run_chain 0.65
SPH_GNUPLOT=/nonexistent bash "$c/deposit.sh" "$c" 10 0.1 > "$c/deposit.log" ||
  fail "run-out off the experiment by more than 10 %: $(cat "$c/deposit.log")"
awk '{ for (i = 1; i <= NF; i++) if ($i == "height") h = $(i + 1) }
     END { exit !(h >= 0.095 && h <= 0.105) }' "$c/deposit.log" ||
  fail "final height off 0.1 m by more than 5 %: $(cat "$c/deposit.log")"
echo "columnCollapse2D: ok ($(cat "$c/deposit.log"))"
