#!/usr/bin/env bash
# sphGenerate's estimate (share/docs/sphGenerate.md, "Size of a generation"): a mistyped dp
# ends at once with the estimate in the message, a count that does not fit in the memory the
# process may use is refused (naming dp and -force), and every run prints its estimate;
# sphSolve prints its own (share/docs/sphSolve.md, "Size of a run").
# Usage: generateSize.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=generateSize
source "$src/tests/tools/caseLib.sh"

base=$work/base
make_generate_case "$base"
gd=system/generateDict
grep -qE '^estimate: about [0-9.e+]+ particles \(water 0.12 m\^2, soil 0.06 m\^2, tank 3 layers along' \
  "$base.generate.log" || fail "no estimate printed: $(cat "$base.generate.log")"

# dp 1e-7 for 1e-2: refused in seconds (the tool's start on a loaded machine takes about one),
# not meshed for hours.
c=$(fresh dpTypo "$base")
set_key "$c/$gd" dp 1e-7
start=$(date +%s.%N)
expect_timeout=10 expect_error dpTypo "$c" "$gd:" "key 'dp'" "1e-07" "particles" "make dp larger" "-force" -- sphGenerate
elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
awk -v e="$elapsed" 'BEGIN { exit !(e < 5.0) }' || fail "dpTypo: took $elapsed s, more than 5 s"
echo "  ok dpTypo in $elapsed s"

# 5e7 particles (0.18 m^2 at dp 6e-5, 15 GB) on a machine that gives the process 8 GB.
c=$(fresh tooMany "$base")
set_key "$c/$gd" dp 6e-5
(
  ulimit -v 8000000
  expect_error tooMany "$c" "key 'dp'" "5.01e+07 particles" "15 GB" "available" "-force" -- sphGenerate
)
for t in sphGenerate sphSolve sphToVTK; do
  "$apps/$t" -help | grep -q -- "-force" || fail "-force is not in $t -help"
done

# sphSolve says what the run needs before it runs (its refusal: tests/solver/RunSizeTest.cpp).
water=$work/water
make_water_case "$water"
"$apps/sphSolve" -case "$water" -steps 1 >"$work/solve.log" 2>&1 || fail "sphSolve: $(cat "$work/solve.log")"
grep -qE '^Memory: about [0-9.]+ [kMG]?B for [0-9]+ particles, [0-9.]+ [kMGT]?B available' "$work/solve.log" ||
  fail "sphSolve printed no memory estimate: $(head -5 "$work/solve.log")"

echo "$me: ok"
