#!/usr/bin/env bash
# Size sweep of the solver's cost (the performance issue's table): the dam break of
# cases/damBreak2DAnchor (2D: Wendland, h = sqrt(2) dp, leapfrog) at 10^4 .. 10^6 particles and
# of cases/damBreak3D (3D) at 10^4 .. 3x10^5, each run by sphBenchmark for 1 and 2 threads.
# Prints one table row per run; the cases are generated in a scratch folder (nothing in the
# source tree changes).
#
#   share/scripts/benchmarkSweep.sh [-b BUILD_DIR] [-d "2 3"] [-t "1 2"] [-w PARTICLE_STEPS]
#
# -w sets the work per run (particles x steps, default 2e7: about 10 s a run on one core).
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$src/build
dims="2 3"
threads="1 2"
work=2e7
while getopts "b:d:t:w:" o; do
  case $o in
  b) build=$OPTARG ;;
  d) dims=$OPTARG ;;
  t) threads=$OPTARG ;;
  w) work=$OPTARG ;;
  *) sed -n '2,10p' "$0" >&2; exit 2 ;;
  esac
done
for tool in "$build/apps/sphGenerate" "$build/tests/sphBenchmark"; do
  [ -x "$tool" ] || { echo "benchmarkSweep: $tool not built (cmake --build $build)" >&2; exit 2; }
done
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# The OpenMP wait policy is left as the user has it (unset: libgomp's default, threads spin
# briefly between parallel regions, as in a user's run). OMP_WAIT_POLICY=passive, which the
# test suite sets to share the cores between tests, costs a solver step about 10-25 % on
# two threads: each of the step's parallel regions then starts by waking sleeping threads.

# dp of each size: 2D water column 1 m x 2 m (N ~ 2/dp^2 + walls), 3D water block
# 0.4 x 0.4 x 0.6 m with a wall shell of 3 dp.
sizes2=(0.014 0.007 0.0045 0.0025 0.0014)
sizes3=(0.03 0.02 0.012 0.009)

printf '%-3s %-7s %9s %7s %5s %9s %11s %11s %6s %6s %6s %6s\n' dim dp particles threads steps \
  ms/step p-steps/s inter/s neigh force% nbr% B/part
for dim in $dims; do
  if [ "$dim" = 2 ]; then sizes=("${sizes2[@]}"); else sizes=("${sizes3[@]}"); fi
  for dp in "${sizes[@]}"; do
    c=$scratch/case$dim-$dp
    rm -rf "$scratch"/case*
    if [ "$dim" = 2 ]; then
      mkdir -p "$c" "$scratch/damBreak2D"
      cp -r "$src/cases/damBreak2D/geometry" "$src/cases/damBreak2D/reference" "$scratch/damBreak2D/"
      cp -r "$src/cases/damBreak2DAnchor/system" "$src/cases/damBreak2DAnchor/constant" "$c/"
      sed -i "s|^geometry .*|geometry  \"$scratch/damBreak2D/geometry/damBreak2D.geo\";|" \
        "$c/system/generateDict"
    else
      cp -r "$src/cases/damBreak3D" "$c"
      rm -rf "$c"/[0-9]* "$c/postProcessing"
      sed -i "s|^t = .*|t = $(awk -v d="$dp" 'BEGIN { print 3 * d }');|" "$c/geometry/damBreak3D.geo"
    fi
    sed -i "s|^dp .*|dp        $dp;|" "$c/system/generateDict"
    "$build/apps/sphGenerate" -case "$c" >"$scratch/gen.log" ||
      { echo "benchmarkSweep: sphGenerate failed for dp $dp:" >&2; tail -3 "$scratch/gen.log" >&2; exit 1; }
    for t in $threads; do
      n=$(awk '/in all\)/ { for (k = 2; k <= NF; k++) if ($k == "in") { v = $(k - 1); sub(/\(/, "", v); print v } }' "$scratch/gen.log")
      steps=$(awk -v w="$work" -v n="${n:-100000}" 'BEGIN { s = int(w / n); print (s < 10 ? 10 : s > 2000 ? 2000 : s) }')
      "$build/tests/sphBenchmark" -case "$c" -steps "$steps" -threads "$t" >"$scratch/bench.log"
      awk -v dim="$dim" -v dp="$dp" -v t="$t" '
        /^particles/ { n = $2 } /^steps/ { s = $2 } /^wall time/ { ms = $5; sub(/\(/, "", ms) }
        /^particle-steps/ { ps = $2 } /^interactions/ { is = $2 } /^neighbours/ { nb = $2 }
        /^phases/ { for (k = 1; k <= NF; k++) { if ($k == "search") ns = $(k + 1); if ($k == "density/force") fp = $(k + 1) } }
        /^peak memory/ { b = $5; sub(/\(/, "", b) }
        END { printf "%-3s %-7s %9d %7d %5d %9.3f %11.4g %11.4g %6.1f %6.1f %6.1f %6d\n", dim, dp, n, t, s, ms, ps, is, nb, fp, ns, b }' \
        "$scratch/bench.log"
    done
  done
done
