#!/usr/bin/env bash
# sphSolve -parallel end to end on a coarse damBreak2D (1418 water and wall particles,
# leapfrog): the serial run and runs on 2, 3 and 4 ranks (sphDecompose, mpirun, sphReconstruct)
# hold the same particles at every write, to the bit (share/docs/parallel.md says why), also
# after a restart of the 2-rank run and after one on 3 ranks from the 2 ranks' reconstructed state,
# with the symplectic integrator and with a moving tank; particles cross the cut planes on the
# way; damBreak3D on 3 ranks too; soil: dry (columnCollapse2D with its friction bed,
# soilColumn3D), under water (submergedSoil2D), porous and sub-cycled (hellerSlide2D), a
# restart of each integrator. In-run functions (reduced over the ranks, or gathered) write
# what the serial run's do, rank 0 gathering only what they read. Rebalancing (twice, then a
# restart) changes no bit; a failure on one rank stops every rank (parallelTests on 2 ranks).
# Then the refusals: a bad balance key, a processor count other than the ranks', and mpirun
# without -parallel.
# Usage: parallelSolve.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=parallelSolve
# shellcheck source=tests/tools/caseLib.sh
source "$src/tests/tools/caseLib.sh"
require_tools sphDecompose sphReconstruct
require_mpi_ranks 2
run_ranks() { # N CASE LOG [OPTION...]: mpirun -np N sphSolve -parallel
  timeout 300 mpirun --oversubscribe -np "$1" "$apps/sphSolve" -parallel -case "$2" "${@:4}" >"$3" 2>&1 ||
    fail "mpirun -np $1 sphSolve -parallel: $(tail -5 "$3")"
}
decompose() { # CASE N
  sed -i "s/numberOfSubdomains .*;/numberOfSubdomains $2;/" "$1/system/decomposeParDict"
  "$apps/sphDecompose" -case "$1" -force >"$1.decompose.log" || fail "sphDecompose: $(cat "$1.decompose.log")"
}

# parallelTests' multi-rank tests (skipped on one rank): a step that fails on one rank alone
# stops the other with one message; a particle walking into the cells no one owns keeps the
# particles and claims its cells, a cell claimed by both ranks going to rank 0; a rebalance's
# map owns two rings around the cells; the map built by window equals the whole map's.
timeout 120 mpirun --oversubscribe -np 2 "$bin/tests/parallelTests" --gtest_filter='TwoRanks*' --gtest_color=no \
  >"$work/twoRanks.log" 2>&1 || fail "mpirun -np 2 parallelTests: $(tail -20 "$work/twoRanks.log")"
grep -q "\[  PASSED  \] 5 tests" "$work/twoRanks.log" || fail "parallelTests on 2 ranks: $(tail -20 "$work/twoRanks.log")"
echo "  ok a failure on one rank stops both, its message agreed; claims of unowned cells; the windowed map equals the whole one (parallelTests on 2 ranks)"

# The case: damBreak2D at dp 0.05, leapfrog, no in-run functions, writes at binary fractions
# (k * writeInterval exact) to 0.125 s, about 640 steps.
base=$work/damBreak2D
cp -r "$src/cases/damBreak2D" "$base"
rm -rf "$base/processor"* "$base/VTK"
set_key "$base/system/generateDict" dp 0.05
"$apps/sphGenerate" -case "$base" >"$work/generate.log" 2>&1 || fail "sphGenerate: $(cat "$work/generate.log")"
cp "$base/system/controlDict" "$work/controlDict.functions" # damBreak2D's fronts, for later
sed -i '/^functions/,$d' "$base/system/controlDict"
set_key "$base/system/controlDict" integrator leapfrog
set_key "$base/system/controlDict" endTime 0.125
set_key "$base/system/controlDict" writeInterval 0.0625
set_key "$base/system/controlDict" logInterval 1000
cat >"$base/system/decomposeParDict" <<'EOT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method             rcb;
EOT

serial=$(fresh serial "$base")
"$apps/sphSolve" -case "$serial" >"$work/serial.log" 2>&1 || fail "sphSolve: $(tail -3 "$work/serial.log")"
same() { # A B WHAT: the same particles, bit for bit
  "$check" -compare "$1" "$2" -tol 0 >"$work/compare.log" || fail "$3: $(cat "$work/compare.log")"
}
as_serial() { # CASE RANKS TIME WHAT: a serial copy of CASE and CASE on RANKS ranks agree at TIME
  local c=$1 n=$2 t=$3 what=$4 s
  s=$(fresh "$(basename "$c")Serial" "$c")
  "$apps/sphSolve" -case "$s" >"$s.log" 2>&1 || fail "sphSolve, $what: $(tail -3 "$s.log")"
  decompose "$c" "$n"
  run_ranks "$n" "$c" "$c.ranks.log"
  "$apps/sphReconstruct" -case "$c" -newTimes >/dev/null || fail "sphReconstruct, $what"
  same "$s/$t/particles" "$c/$t/particles" "$what on $n ranks"
  echo "  ok $what on $n ranks: the serial particles at $t s, to the bit"
}

for n in 2 3 4; do
  c=$(fresh ranks$n "$base")
  decompose "$c" "$n"
  run_ranks "$n" "$c" "$work/ranks$n.log"
  grep -q "Parallel: $n ranks" "$work/ranks$n.log" || fail "no parallel banner: $(head -3 "$work/ranks$n.log")"
  grep -qE "Parallel: communication .* [0-9.e+-]+ s of rank 0's [0-9.e+-]+ s \([0-9.e+-]+ %\), at most" "$work/ranks$n.log" ||
    fail "no communication time: $(tail -2 "$work/ranks$n.log")"
  moved=$(sed -nE 's/Parallel: ([0-9]+) particles migrated.*/\1/p' "$work/ranks$n.log")
  [ "${moved:-0}" -gt 0 ] || fail "$n ranks: no particle crossed a cut plane: $(tail -2 "$work/ranks$n.log")"
  # The water's front runs into cells that no one owned at the start: claimed on the way.
  claims=$(sed -nE 's/Parallel: ([0-9]+) claims of unowned cells.*/\1/p' "$work/ranks$n.log")
  [ "${claims:-0}" -gt 0 ] || fail "$n ranks: no cell claimed: $(tail -4 "$work/ranks$n.log")"
  for k in $(seq 0 $((n - 1))); do
    [ -s "$c/processor$k/0.125/particles" ] || fail "$n ranks: processor$k/0.125/particles not written"
  done
  "$apps/sphReconstruct" -case "$c" -newTimes >"$work/reconstruct$n.log" ||
    fail "sphReconstruct: $(cat "$work/reconstruct$n.log")"
  for t in 0.0625 0.125; do
    same "$serial/$t/particles" "$c/$t/particles" "$n ranks at t = $t"
  done
  echo "  ok $n ranks: the serial particles at 0.0625 and 0.125 s, to the bit; $moved migrated, $claims claims of unowned cells"
done

# A restart: 2 ranks to 0.0625 s, then on from the processors' latest time.
c=$(fresh restart "$base")
decompose "$c" 2
set_key "$c/system/controlDict" endTime 0.0625
run_ranks 2 "$c" "$work/restart1.log"
set_key "$c/system/controlDict" endTime 0.125
run_ranks 2 "$c" "$work/restart2.log"
grep -q "time 0.0625 -> 0.125 s" "$work/restart2.log" || fail "the restart did not start at 0.0625 s: $(head -12 "$work/restart2.log")"
"$apps/sphReconstruct" -case "$c" -newTimes >/dev/null || fail "sphReconstruct of the restart"
same "$serial/0.125/particles" "$c/0.125/particles" "the restarted 2-rank run"
echo "  ok restarted at 0.0625 s on 2 ranks: the serial particles at 0.125 s, to the bit"

# Another rank count: 2 ranks to 0.0625 s, reconstructed and decomposed again into 3, on to
# 0.125 s. The reconstructed state is sorted by id, so the 3-rank run equals to the bit a serial
# run resumed from that state, and the straight serial run to round-off.
c=$(fresh recount "$base")
decompose "$c" 2
set_key "$c/system/controlDict" endTime 0.0625
run_ranks 2 "$c" "$work/recount1.log"
"$apps/sphReconstruct" -case "$c" -latestTime >/dev/null || fail "sphReconstruct of the 2-rank run"
rm -rf "$c/0" "$c/processor"*
decompose "$c" 3
[ -s "$c/processor2/0.0625/particles" ] || fail "sphDecompose did not decompose the latest time 0.0625"
resumed=$(fresh recountSerial "$c")
rm -rf "$resumed/processor"*
set_key "$c/system/controlDict" endTime 0.125
set_key "$resumed/system/controlDict" endTime 0.125
run_ranks 3 "$c" "$work/recount2.log"
grep -q "time 0.0625 -> 0.125 s" "$work/recount2.log" || fail "the 3-rank run did not start at 0.0625 s: $(head -12 "$work/recount2.log")"
"$apps/sphSolve" -case "$resumed" >"$work/recountSerial.log" 2>&1 || fail "sphSolve from the reconstructed state: $(tail -3 "$work/recountSerial.log")"
"$apps/sphReconstruct" -case "$c" -newTimes >/dev/null || fail "sphReconstruct of the 3-rank run"
same "$resumed/0.125/particles" "$c/0.125/particles" "2 ranks then 3"
"$check" -compare "$serial/0.125/particles" "$c/0.125/particles" -tol 1e-6 >"$work/compare.log" ||
  fail "2 ranks then 3 against the straight serial run: $(cat "$work/compare.log")"
drift=$(awk '$1 == "position" { print $6 }' "$work/compare.log")
echo "  ok 2 ranks to 0.0625 s, then 3: a serial run resumed there to the bit; the straight one within 1e-6 (positions ${drift:-?} m)"

# The symplectic integrator (two evaluations a step) on 2 ranks, to 0.0625 s: the serial
# particles too.
sym=$(fresh symplectic "$base")
set_key "$sym/system/controlDict" integrator symplectic
set_key "$sym/system/controlDict" endTime 0.0625
as_serial "$sym" 2 0.0625 "the symplectic integrator"
# A moving tank (a displacement table for its wall patch) on 2 ranks, to 0.0625 s.
mv=$(fresh moving "$base")
set_key "$mv/system/controlDict" endTime 0.0625
sed -i 's|^\( *\)frictionAngle 0;|&\n\1motion { type table; file "constant/motion.dat"; }|' "$mv/constant/wallPatches"
grep -q "motion {" "$mv/constant/wallPatches" || fail "could not give the tank a motion"
printf '0 0 0\n0.5 0.05 0.02\n1 0 0\n' >"$mv/constant/motion.dat"
as_serial "$mv" 2 0.0625 "a moving tank"
grep -q "prescribed motion" "$mv.ranks.log" || fail "the tank does not move: $(head -12 "$mv.ranks.log")"

# In-run functions reduced over the ranks: damBreak2D's two fronts (maxima) and an energy sum
# (exact sums) write what the serial run writes.
fn=$(fresh functions "$base")
cp "$work/controlDict.functions" "$fn/system/controlDict"
set_key "$fn/system/controlDict" integrator leapfrog
set_key "$fn/system/controlDict" endTime 0.0625
set_key "$fn/system/controlDict" writeInterval 0.0625
sed -i '/^functions/{n;s|^{|{\n    energy { type energy; interval 0.005; }|}' "$fn/system/controlDict"
grep -q "type energy;" "$fn/system/controlDict" || fail "could not add the energy function"
fn3=$(fresh functions3 "$fn")
fnSerial=$(fresh functionsSerial "$fn")
"$apps/sphSolve" -case "$fnSerial" >"$work/fnSerial.log" 2>&1 || fail "sphSolve with functions: $(tail -3 "$work/fnSerial.log")"
decompose "$fn" 2
run_ranks 2 "$fn" "$work/functions.log"
for f in front/0/front.dat tip/0/front.dat energy/0/energy.dat; do
  [ -s "$fnSerial/postProcessing/$f" ] || fail "the serial run wrote no postProcessing/$f: $(ls -R "$fnSerial/postProcessing")"
  cmp -s "$fnSerial/postProcessing/$f" "$fn/postProcessing/$f" ||
    fail "postProcessing/$f differs on 2 ranks: $(diff "$fnSerial/postProcessing/$f" "$fn/postProcessing/$f" | head -5)"
done
[ ! -e "$fn/processor0/postProcessing" ] || fail "rank 0 wrote into its processor folder"
# The fronts and the energy are reduced over the ranks (exact sums, maxima): 3 ranks too.
decompose "$fn3" 3
run_ranks 3 "$fn3" "$work/functions3.log"
for f in front/0/front.dat tip/0/front.dat energy/0/energy.dat; do
  cmp -s "$fnSerial/postProcessing/$f" "$fn3/postProcessing/$f" ||
    fail "postProcessing/$f differs on 3 ranks: $(diff "$fnSerial/postProcessing/$f" "$fn3/postProcessing/$f" | head -5)"
done
echo "  ok in-run functions on 2 and 3 ranks: front, tip and energy as the serial run writes them"

# 3D: damBreak3D at dp 0.04 (10,428 particles, symplectic) on 3 ranks, 116 steps.
d3=$work/damBreak3D
cp -r "$src/cases/damBreak3D" "$d3"
rm -rf "$d3/processor"* "$d3/VTK"
set_key "$d3/system/generateDict" dp 0.04
"$apps/sphGenerate" -case "$d3" >"$work/generate3D.log" 2>&1 || fail "sphGenerate 3D: $(cat "$work/generate3D.log")"
set_key "$d3/system/controlDict" endTime 0.03125
set_key "$d3/system/controlDict" writeInterval 0.03125
cp "$base/system/decomposeParDict" "$d3/system/"
# sphDecompose -report counts the halo the run exchanges: the halo copies of the first step
# on 3 and 4 ranks, as the run logs them, are the report's.
counts=()
windows=()
for n in 3 4; do
  c=$(fresh firstStep$n "$d3")
  decompose "$c" "$n"
  run_ranks "$n" "$c" "$c.log" -steps 1
  ran=$(sed -nE 's/.* ([0-9]+) halo copies a step.*/\1/p' "$c.log")
  "$apps/sphDecompose" -case "$c" -report "$n" >"$c.report.log" || fail "sphDecompose -report $n: $(cat "$c.report.log")"
  counted=$(awk -v n="$n" '!/^#/ && $1 == n { print $5 }' "$c/postProcessing/decompose/0/report.dat")
  [ -n "$ran" ] && [ "$ran" = "$counted" ] || fail "$n ranks: the run's first step has ${ran:-no} halo copies, -report counts ${counted:-none}"
  counts+=("$ran")
  # Each rank's window of the grid (the log's Grid: line): the largest is the report's, and
  # smaller than the grid.
  grid=$(grep '^Grid: ' "$c.log") || fail "$n ranks: no Grid: line in the log"
  largest=$(echo "$grid" | grep -oE '[0-9]+ (of [0-9]+ cells )?on rank' | awk '$1 > m { m = $1 } END { print m }')
  total=$(echo "$grid" | sed -nE 's/^Grid: [0-9]+ of ([0-9]+) cells.*/\1/p')
  reported=$(awk -v n="$n" '!/^#/ && $1 == n { print $14 }' "$c/postProcessing/decompose/0/report.dat")
  [ "$largest" = "$reported" ] && [ "$largest" -lt "$total" ] ||
    fail "$n ranks: the largest window ${largest:-none} of $total cells, -report's ${reported:-none}: $grid"
  windows+=("$largest")
done
echo "  ok sphDecompose -report 3,4: the halo copies of damBreak3D's first step on 3 and 4 ranks (${counts[*]}), the largest window (${windows[*]} of $total cells)"
as_serial "$d3" 3 0.03125 "damBreak3D"

# Soil, dry (Drucker-Prager, Coulomb bed friction): the halo carries the stresses, and the bed
# normals after the wall pass; the leapfrog's soil fields (strain rate, spin) migrate.
soil_case() { # NAME CASE DP ENDTIME WRITEINTERVAL [ORIGIN]: a generated coarse copy of cases/CASE
  local c=$work/$1
  cp -r "$src/cases/$2" "$c"
  rm -rf "$c/processor"* "$c/VTK" "$c/postProcessing" "$c"/[0-9]*
  [ "$3" = - ] || set_key "$c/system/generateDict" dp "$3"
  [ -z "${6:-}" ] || set_key "$c/system/generateDict" latticeOrigin "$6"
  "$apps/sphGenerate" -case "$c" >"$c.generate.log" 2>&1 || fail "sphGenerate $2: $(cat "$c.generate.log")"
  sed -i '/^functions/,$d' "$c/system/controlDict"
  set_key "$c/system/controlDict" endTime "$4"
  set_key "$c/system/controlDict" writeInterval "$5"
  set_key "$c/system/controlDict" logInterval 100000
  cp "$base/system/decomposeParDict" "$c/system/"
  echo "$c"
}
migrated() { # LOG: the particles the run's log says migrated
  sed -nE 's/Parallel: ([0-9]+) particles migrated.*/\1/p' "$1"
}
restarted_as_serial() { # CASE RANKS T1 T2 WHAT: CASE on RANKS ranks to T1, restarted to T2 (its
  # endTime), equals a serial copy at T1 and T2; prints the particles migrated
  local c=$1 n=$2 t1=$3 t2=$4 what=$5 s t
  s=$(fresh "$(basename "$c")Serial" "$c")
  "$apps/sphSolve" -case "$s" >"$s.log" 2>&1 || fail "sphSolve, $what: $(tail -3 "$s.log")"
  decompose "$c" "$n"
  set_key "$c/system/controlDict" endTime "$t1"
  run_ranks "$n" "$c" "$c.ranks1.log"
  set_key "$c/system/controlDict" endTime "$t2"
  run_ranks "$n" "$c" "$c.ranks2.log"
  "$apps/sphReconstruct" -case "$c" -newTimes >/dev/null || fail "sphReconstruct, $what"
  for t in "$t1" "$t2"; do
    same "$s/$t/particles" "$c/$t/particles" "$what on $n ranks, restarted at $t1 s, t = $t"
  done
  echo "  ok $what on $n ranks, restarted at $t1 s: the serial particles at $t1 and $t2 s, to the bit" >&2
  echo $(($(migrated "$c.ranks1.log") + $(migrated "$c.ranks2.log")))
}
# columnCollapse2D at dp 0.01 (195 soil, 111 wall particles), symplectic, 878 steps to 0.1 s,
# on 2 ranks; leapfrog on 2 ranks restarted at 0.05 s.
cc=$(soil_case columnCollapse2D columnCollapse2D 0.01 0.1 0.05)
as_serial "$(fresh collapse2 "$cc")" 2 0.1 "columnCollapse2D (dry soil, bed friction)"
lf=$(fresh collapseLeapfrog "$cc")
set_key "$lf/system/controlDict" integrator leapfrog
# Far walls weighed as the others: the cut then lies off the column's middle, where the
# collapsing soil crosses it (with the far walls light it halves the column, and none crosses).
echo "weights { wallFar 1; }" >>"$lf/system/decomposeParDict"
moved=$(restarted_as_serial "$lf" 2 0.05 0.1 "columnCollapse2D, leapfrog")
[ "$moved" -gt 0 ] || fail "leapfrog soil: no particle crossed a cut plane"
# soilColumn3D at its dp 0.1 (1000 soil particles in a box), 3 ranks, 17 steps.
as_serial "$(soil_case soilColumn3D soilColumn3D - 0.005 0.005)" 3 0.005 "soilColumn3D"

# Soil with water: the halo takes the water at soil after its pass (submergedSoil2D at dp
# 0.04, 250 soil and 250 water particles, 856 steps to 0.1 s, on 3 ranks), and the porosity
# after its pass and each soil sub-step's state (hellerSlide2D at dp 0.02, 3270 water, 172
# soil, 1107 wall particles: a porous slide sub-cycled in 3 to 4, moving walls, leapfrog, 418
# steps to 0.05 s; its soil weighted so that the cut halves the slide), restarted at 0.025 s.
# Its mixing count (interpenetration, every 0.005 s) is distributed: each rank counts its own
# particles over them and the other ranks' near them (exact kernel sums), on 3 and 2 ranks the
# serial run's file byte for byte.
sm=$(soil_case submerged submergedSoil2D 0.04 0.1 0.05)
cat >>"$sm/system/controlDict" <<'EOT'
functions
{
    mixing { type interpenetration; phases (water soil); interval 0.005; }
}
EOT
sm2=$(fresh submerged2 "$sm")
as_serial "$sm" 3 0.1 "submergedSoil2D (water at soil)"
mixing=mixing/0/fraction.dat
[ "$(grep -vc '^#' "${sm}Serial/postProcessing/$mixing")" -eq 21 ] ||
  fail "the serial run's mixing count has not 21 rows: $(cat "${sm}Serial/postProcessing/$mixing")"
decompose "$sm2" 2
run_ranks 2 "$sm2" "$sm2.ranks.log"
for c in "$sm" "$sm2"; do
  cmp -s "${sm}Serial/postProcessing/$mixing" "$c/postProcessing/$mixing" ||
    fail "$mixing differs on $(basename "$c"): $(diff "${sm}Serial/postProcessing/$mixing" "$c/postProcessing/$mixing" | head -5)"
done
grep -q "^Functions: .*copies received by the ranks for kernel sums" "$sm.ranks.log" ||
  fail "the log counts no nearby copies: $(grep "^Functions" "$sm.ranks.log")"
echo "  ok submergedSoil2D's mixing count on 3 and 2 ranks: the serial file ($(awk '!/^#/ { n += $4 + $5 } END { print n + 0 }' "${sm}Serial/postProcessing/$mixing") particles counted inside the other phase over the samples)"
hs=$(soil_case hellerSlide2D hellerSlide2D 0.02 0.05 0.025 "(0.01 0)")
echo "weights { water 1; soil 1000; wall 1; }" >>"$hs/system/decomposeParDict"
restarted_as_serial "$hs" 2 0.025 0.05 "hellerSlide2D (porous, sub-cycled)" >/dev/null
grep -q "soil in [2-9]" "$hs.ranks2.log" || fail "hellerSlide2D: the soil is not sub-cycled: $(tail -3 "$hs.ranks2.log")"
[ "$(grep -cE "processor[01] .* [1-9][0-9]* soil," "$hs.decompose.log")" -eq 2 ] ||
  fail "hellerSlide2D: the cut does not halve the slide: $(cat "$hs.decompose.log")"

# Rebalancing: the water column runs right across the x cut of 2 ranks (walls weighted 0.1,
# so the water decides the cut); a check every 50 steps repartitions above 1.02 (steps 250 and
# 500: 1.025 -> 1.006, 1.021 -> 1.001 when measured), restarted at 0.0625 s from the rebalanced
# processor files to 0.125 s. The serial particles at both times, to the bit.
rb=$(fresh rebalance "$base")
printf 'weights { water 1; soil 1; wall 0.1; }\nbalance { interval 50; threshold 1.02; }\n' \
  >>"$rb/system/decomposeParDict"
decompose "$rb" 2
set_key "$rb/system/controlDict" endTime 0.0625
run_ranks 2 "$rb" "$work/rebalance1.log"
set_key "$rb/system/controlDict" endTime 0.125
run_ranks 2 "$rb" "$work/rebalance2.log"
"$apps/sphReconstruct" -case "$rb" -newTimes >/dev/null || fail "sphReconstruct of the rebalanced run"
for t in 0.0625 0.125; do
  same "$serial/$t/particles" "$rb/$t/particles" "rebalanced on 2 ranks, restarted at 0.0625 s, t = $t"
done
lines=$(grep -hE "^Rebalanced at step [0-9]+, t = [0-9.e+-]+ s: imbalance [0-9.]+ -> [0-9.]+, [0-9]+ particles migrated" \
  "$work/rebalance1.log" "$work/rebalance2.log" || true)
[ "$(echo "$lines" | grep -c .)" -ge 2 ] || fail "fewer than 2 rebalances: $(grep Parallel "$work/rebalance1.log")"
echo "$lines" | awk '{ if (!($12 + 0 < $10 + 0)) bad = 1 } END { exit bad }' ||
  fail "a rebalance did not lower the imbalance: $lines"
grep -qE "^Parallel: [1-9][0-9]* rebalances in [0-9]+ checks" "$work/rebalance1.log" ||
  fail "the end of the run counts no rebalance: $(tail -2 "$work/rebalance1.log")"
grep -q "^Parallel: 0 rebalances (no balance" "$work/ranks2.log" || fail "no balance { }: $(tail -1 "$work/ranks2.log")"
echo "  ok rebalanced $(echo "$lines" | grep -c .) times on 2 ranks ($(echo "$lines" | awk '{ sub(",", "", $12); printf "%s%s -> %s", sep, $10, $12; sep = ", " }')), restarted: the serial particles, to the bit"

# In-run functions that read part of the case (hellerSlide2D at dp 0.02, 4543 particles, to
# 0.0125 s, 11 samples): wave gauges (their strips), points (the support around each), the
# slide's measures (reduced over the ranks, its particles near the profile lines gathered) and,
# every fifth sample, a mixing count (water and soil, distributed: nothing gathered for it).
# Rank 0 gathers only what the due functions read (225 particles a sample when measured, 1102
# with the mixing count gathered), and their files are the serial run's, byte for byte.
pf=$(soil_case probes hellerSlide2D 0.02 0.0125 0.0125 "(0.01 0)")
cat >>"$pf/system/controlDict" <<'EOT'
functions
{
    waves  { type waveGauge; phase water; locations (0.5 1.5 3.0); stillWaterLevel 0.3; interval 0.00125; }
    probes { type points; fields (p U rho); points ((0.5 0.1) (1.5 0.2)); phase water; interval 0.00125; }
    slide  { type slideProfile; phase gravel; slope { origin (0 0.3); direction (1 -1); }
             positions (-0.5 0); impact yes; interval 0.00125; }
    mixing { type interpenetration; phases (water gravel); interval 0.00625; }
}
EOT
pfSerial=$(fresh probesSerial "$pf")
"$apps/sphSolve" -case "$pfSerial" >"$pfSerial.log" 2>&1 || fail "sphSolve with probes: $(tail -3 "$pfSerial.log")"
decompose "$pf" 2
run_ranks 2 "$pf" "$pf.ranks.log"
files=$(cd "$pfSerial/postProcessing" && find . -name '*.dat' | sort)
[ "$(echo "$files" | wc -l)" -eq 9 ] || fail "the serial run wrote not 9 files: $files"
for f in $files; do
  cmp -s "$pfSerial/postProcessing/$f" "$pf/postProcessing/$f" ||
    fail "postProcessing/$f differs on 2 ranks: $(diff "$pfSerial/postProcessing/$f" "$pf/postProcessing/$f" | head -5)"
done
line=$(grep "^Functions: " "$pf.ranks.log") || fail "no gathered count in the log: $(tail -5 "$pf.ranks.log")"
read -r mean most total < <(echo "$line" | sed -nE 's/.* ([0-9]+) mean, ([0-9]+) at most, of the case.s ([0-9]+) .*/\1 \2 \3/p')
[ -n "${total:-}" ] && [ "$total" -eq 4543 ] && [ $((4 * most)) -lt "$total" ] && [ $((3 * mean)) -lt "$total" ] ||
  fail "rank 0 gathered too much: $line"
echo "  ok gauges, points, slide and mixing on 2 ranks: the serial files; rank 0 gathered $mean particles a sample (at most $most) of $total"

# Bad input: one line naming it (one rank, no mpirun).
one=$(fresh one "$base")
decompose "$one" 1
tool=(sphSolve -parallel)
base=$one
bad balanceInterval 'echo "balance { interval 0; threshold 1.2; }" >>system/decomposeParDict' \
  "decomposeParDict" "interval"
bad processors 'rm -rf processor0' "no processor folders" "sphDecompose"


# On 2 ranks a refusal is one message, from one rank; more ranks than processor folders too.
c=$(fresh refuse2 "$work/ranks2")
echo "balance { interval 10; treshold 1.2; }" >>"$c/system/decomposeParDict"
status=0
timeout 120 mpirun --oversubscribe -np 2 "$apps/sphSolve" -parallel -case "$c" >"$work/refuse2.log" 2>&1 || status=$?
[ "$status" -ne 0 ] || fail "2 ranks ran with balance { treshold }"
[ "$(grep -c "sphSolve: error: " "$work/refuse2.log")" -eq 1 ] || fail "not one message: $(cat "$work/refuse2.log")"
grep -q "decomposeParDict.*treshold" "$work/refuse2.log" || fail "$(cat "$work/refuse2.log")"
status=0
timeout 120 mpirun --oversubscribe -np 3 "$apps/sphSolve" -parallel -case "$work/ranks2" >"$work/count.log" 2>&1 || status=$?
[ "$status" -ne 0 ] || fail "3 ranks ran a case of 2 processor folders"
[ "$(grep -c "sphSolve: error: " "$work/count.log")" -eq 1 ] || fail "not one message: $(cat "$work/count.log")"
grep -q "2 processor folders for 3 ranks" "$work/count.log" || fail "$(cat "$work/count.log")"
echo "  ok 2 and 3 ranks: one message (a misspelt balance key; 2 processor folders for 3 ranks)"

# A write that fails on one rank (a file where its time folder goes) ends both, one message.
c=$(fresh unwritable "$work/ranks2")
rm -rf "$c/processor"*/0.0625 "$c/processor"*/0.125
touch "$c/processor1/0.0625"
status=0
timeout 120 mpirun --oversubscribe -np 2 "$apps/sphSolve" -parallel -case "$c" >"$work/unwritable.log" 2>&1 || status=$?
[ "$status" -ne 0 ] && [ "$status" -ne 124 ] || fail "exit $status with processor1 unwritable: $(tail -3 "$work/unwritable.log")"
[ "$(grep -c "sphSolve: error: " "$work/unwritable.log")" -eq 1 ] || fail "not one message: $(cat "$work/unwritable.log")"
grep -q "processor1/0.0625" "$work/unwritable.log" || fail "$(cat "$work/unwritable.log")"
echo "  ok a write failing on rank 1 ends both ranks, one message"

# mpirun without -parallel: every rank would run the whole case.
status=0
timeout 120 mpirun --oversubscribe -np 2 "$apps/sphSolve" -case "$serial" -steps 1 >"$work/noflag.log" 2>&1 || status=$?
[ "$status" -ne 0 ] || fail "sphSolve ran on 2 ranks without -parallel"
grep -q "started on 2 ranks without -parallel" "$work/noflag.log" || fail "$(cat "$work/noflag.log")"
echo "  ok mpirun -np 2 sphSolve without -parallel: refused"
echo "parallelSolve: ok"
