#!/usr/bin/env bash
# sphBenchmark (the README's benchmark command) on cases/hydrostatic2D, coarse (dp 0.03 m):
# 20 steps print every figure of the report (particles, steps, wall time, particle-steps/s,
# interactions/s, neighbours per particle, the phases' shares, peak memory) and write nothing;
# a case already at its endTime is refused with a message naming it, not timed as 0 steps.
# Usage: benchmark.sh SOURCE_DIR BINARY_DIR
me=hydrostatic2D
. "$1/tests/tools/validationCase.sh"
bench=$2/tests/sphBenchmark
sed -i "s/^dp .*/dp        0.03;/" "$c/system/generateDict"
run_tool sphGenerate
"$bench" -case "$c" -steps 20 -threads 1 > "$c/bench.log" 2>&1 || fail "sphBenchmark: $(tail -3 "$c/bench.log")"
for line in "particles " "steps         20 " "wall time " "particle-steps/s " "interactions/s " \
  "neighbours/particle " "phases        neighbour search" "peak memory "; do
  grep -q "^$line" "$c/bench.log" || fail "no '$line' line: $(cat "$c/bench.log")"
done
ls -d "$c"/[1-9]* > /dev/null 2>&1 && fail "sphBenchmark wrote a time directory"
# The same case run to its end first: nothing left to time.
sed -i 's/^endTime .*/endTime       0.01;/; s/^writeInterval .*/writeInterval 0.01;/' "$c/system/controlDict"
run_tool sphSolve
if "$bench" -case "$c" -steps 20 > "$c/bench2.log" 2>&1; then fail "timed a finished case: $(cat "$c/bench2.log")"; fi
grep -q "nothing to time: the run starts at t = 0.01 s" "$c/bench2.log" || fail "unclear refusal: $(cat "$c/bench2.log")"
echo "benchmark: ok"
