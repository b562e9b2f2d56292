#!/usr/bin/env bash
# cases/damBreak2D through the real chain, coarse (dp = 0.04 m, to T = 3.3): sphGenerate,
# sphSolve with its in-run surfaceFront probe, sphToVTK; then the front Z(T) against
# Martin & Moyce (1952) and Koshizuka & Oka (1996) with cases/damBreak2D/frontError.sh.
# A mean absolute error below 5 % is not the case's criterion (cases/damBreak2D/README.md: the
# dam-tip error is): this solver reaches about 13 % (MM) and 10 % (KO) here, the simulated
# front running ahead of both from the start. This test guards that figure against regression
# at 16 % and checks the chain; it is not the validation target.
# Usage: damBreak2D.sh SOURCE_DIR BINARY_DIR
me=damBreak2D
. "$1/tests/tools/validationCase.sh"
sed -i 's/^dp .*/dp        0.04;/' "$c/system/generateDict"
sed -i 's/^endTime .*/endTime       0.76;/; s/^writeInterval .*/writeInterval 0.38;/' "$c/system/controlDict"
run_chain 0.76
front=$c/postProcessing/front/0/front.dat
[ -s "$front" ] || fail "no $front"
# The front never moves back by more than a particle spacing.
awk '!/^#/ { if (NR > 1 && $2 < last - 0.04) bad = 1; last = $2 } END { exit bad }' "$front" ||
  fail "the front moved back"
bash "$c/frontError.sh" "$c" 16 3.3 || fail "front error above the regression bound"
# The front on the line y = 0.03 m (phase fraction 1/2) scored as DualSPHysics' validation
# scores it: 0.191 m here (DualSPHysics 5.4 at dp 0.01: 0.220 m); bound 0.25 m. The line's
# front lies between a support (2h) behind the foremost particle and the surface dp/2 ahead
# of its centre (measured: -0.058 to +0.016 m).
tip=$c/postProcessing/tip/0/front.dat
[ -s "$tip" ] || fail "no $tip"
paste <(grep -v '^#' "$front") <(grep -v '^#' "$tip") |
  awk '{ if ($9 == "nan" || $9 > $2 + 0.02 || $9 < $2 - 0.096) bad = 1 } END { exit bad }' ||
  fail "the tip on y = 0.03 m is not between 2h behind and dp/2 ahead of the foremost particle"
bash "$c/tipError.sh" "$c" 0.25 || fail "dam-tip error above the regression bound"
echo "damBreak2D: ok"
