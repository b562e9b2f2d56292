#!/usr/bin/env bash
# The decomposed case's tools end to end on a coarse damBreak2D (water and walls): sphDecompose
# into 3 subdomains, sphReconstruct back to the same particles (and the same bytes as a
# 1-subdomain round trip, the serial file sorted by id), sphToVTK's .pvtp per time, more
# subdomains than occupied cells, and the refusals (existing processor folders, a time the
# case holds, bad dictionaries, mpirun with 2 ranks).
# Usage: decompose.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=decompose
# shellcheck source=tests/tools/caseLib.sh
source "$src/tests/tools/caseLib.sh"
require_tools sphDecompose sphReconstruct

base=$work/damBreak2D
cp -r "$src/cases/damBreak2D" "$base"
rm -rf "$base/processor"* "$base/VTK"
set_key "$base/system/generateDict" dp 0.05
"$apps/sphGenerate" -case "$base" >"$work/generate.log" 2>&1 || fail "sphGenerate: $(cat "$work/generate.log")"
cat >"$base/system/decomposeParDict" <<'EOT'
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 3;
method             rcb;
weights            { water 1; soil 1.3; wall 0.3; }
balance            { interval 100; threshold 1.1; }
EOT
cp "$base/0/particles" "$work/original"
count() { "$check" -info "$1" | sed -E 's/.*count ([0-9]+).*/\1/'; }
total=$(count "$work/original")

# Decompose into 3: every particle in exactly one processor file, the report per processor.
"$apps/sphDecompose" -case "$base" >"$work/decompose.log" || fail "sphDecompose: $(cat "$work/decompose.log")"
sum=0
for k in 0 1 2; do
  [ -s "$base/processor$k/0/particles" ] || fail "processor$k/0/particles not written"
  sum=$((sum + $(count "$base/processor$k/0/particles")))
  grep -q "processor$k .* particles (.* water, 0 soil, .* wall: .* far) in .* cells, weight" "$work/decompose.log" ||
    fail "no line for processor$k: $(cat "$work/decompose.log")"
done
[ ! -e "$base/processor3" ] || fail "a fourth processor folder"
[ "$sum" -eq "$total" ] || fail "the processors hold $sum particles, the case $total"
imbalance=$(sed -nE 's/.*imbalance \(largest weight \/ mean\) ([0-9.]+).*/\1/p' "$work/decompose.log")
[ -n "$imbalance" ] || fail "no imbalance line: $(cat "$work/decompose.log")"
awk -v x="$imbalance" 'BEGIN { exit !(x >= 1 && x < 1.1) }' || fail "imbalance $imbalance"
echo "  ok 3 subdomains: $total particles, imbalance $imbalance"

# -report: partitions into each count and writes the table alone (no processor folder); its
# row for 3 has the imbalance of the decomposition above; 1 subdomain has no halo.
rep=$(fresh report "$base")
rm -rf "$rep/processor"*
"$apps/sphDecompose" -case "$rep" -report 1,2,3 >"$work/report.log" || fail "sphDecompose -report: $(cat "$work/report.log")"
table=$rep/postProcessing/decompose/0/report.dat
[ -s "$table" ] || fail "-report wrote no $table"
[ -z "$(ls -d "$rep/processor"* 2>/dev/null)" ] || fail "-report wrote processor folders"
[ "$(grep -vc '^#' "$table")" -eq 3 ] || fail "not 3 rows in $table: $(cat "$table")"
grep -q "^# ranks  *empty  *imbalance" "$table" || fail "no column header in $table"
grep -qF "$(grep -v '^#' "$table" | tail -1)" "$work/report.log" || fail "stdout lacks the table: $(cat "$work/report.log")"
row() { awk -v n="$1" '!/^#/ && $1 == n' "$table"; }
[ "$(row 3 | awk '{ print $3 }')" = "$imbalance" ] || fail "-report 3's imbalance is not $imbalance: $(row 3)"
[ "$(row 1 | awk '{ print $5 + $10 }')" = 0 ] || fail "1 subdomain with a halo: $(row 1)"
awk '!/^#/ && $1 > 1 && !($5 > 0 && $6 > 0 && $10 >= 1 && $13 == 48 * $5) { exit 1 }' "$table" ||
  fail "a row without a halo, or bytes other than 48 a 2D copy: $(cat "$table")"
echo "  ok -report 1,2,3: $table, no processor folder, the imbalance $imbalance at 3"
for value in 0 4,,8 abc 2, 70000 -3; do
  expect_error "report$value" "$rep" "-report $value: " "is not a subdomain count" -- sphDecompose "-report=$value"
done

# An earlier decomposition is kept unless -force.
expect_error existing "$base" "processor0 ... processor2" "-force" -- sphDecompose
"$apps/sphDecompose" -case "$base" -force >"$work/force.log" || fail "sphDecompose -force: $(cat "$work/force.log")"
grep -q "removing .*processor0 (-force)" "$work/force.log" || fail "-force did not say what it removed"

# Reconstruct: the case's own 0/particles is not replaced unless asked.
expect_error holds "$base" "0/particles exists" "-newTimes" "-force" -- sphReconstruct
"$apps/sphReconstruct" -case "$base" -newTimes >"$work/new.log" || fail "sphReconstruct -newTimes: $(cat "$work/new.log")"
grep -q "reconstructed 0 times" "$work/new.log" || fail "-newTimes replaced a time: $(cat "$work/new.log")"
"$apps/sphReconstruct" -case "$base" -force -latestTime >"$work/reconstruct.log" ||
  fail "sphReconstruct: $(cat "$work/reconstruct.log")"
"$check" -compare "$work/original" "$base/0/particles" -tol 0 >"$work/compare.log" ||
  fail "reconstructed particles differ: $(cat "$work/compare.log")"
# The same bytes as the serial file sorted by id: a 1-subdomain round trip writes that.
one=$(fresh one "$base")
rm -rf "$one/processor"*
sed -i 's/numberOfSubdomains 3;/numberOfSubdomains 1;/' "$one/system/decomposeParDict"
"$apps/sphDecompose" -case "$one" >/dev/null || fail "sphDecompose into 1"
"$apps/sphReconstruct" -case "$one" -force >/dev/null || fail "sphReconstruct of 1"
cmp -s "$one/0/particles" "$base/0/particles" || fail "3 subdomains reconstruct other bytes than 1"
echo "  ok reconstructed: the original particles, the bytes of the serial file sorted by id"

# sphToVTK: the decomposed case when the top has no time (as a parallel run leaves it), and
# with -decomposed beside the case's own times.
check_pvtp() { # CASE_DIR
  local vtk=$1/VTK pvtp=$1/VTK/damBreak2D_0.pvtp piece
  [ -s "$pvtp" ] || fail "no $pvtp"
  if command -v xmllint >/dev/null; then
    xmllint --noout "$pvtp" || fail "$pvtp is not well-formed XML"
  fi
  [ "$(grep -c "<Piece Source=" "$pvtp")" -eq 3 ] || fail "$pvtp lists other than 3 pieces"
  for piece in $(sed -nE 's/.*<Piece Source="([^"]+)".*/\1/p' "$pvtp"); do
    [ -s "$vtk/$piece" ] || fail "the piece $piece of $pvtp is missing"
    head -c 300 "$vtk/$piece" | grep -q '<VTKFile type="PolyData"' || fail "$piece is no VTK PolyData file"
  done
  grep -q 'file="damBreak2D_0.pvtp"' "$vtk/damBreak2D.pvd" || fail "the .pvd does not list the .pvtp"
}
mkdir "$work/top"
top=$work/top/damBreak2D # the case's name names the VTK files
cp -r "$base" "$top"
rm -rf "$top/0"
"$apps/sphToVTK" -case "$top" >"$work/vtk.log" || fail "sphToVTK: $(cat "$work/vtk.log")"
grep -q "reading its processor folders" "$work/vtk.log" || fail "no note on the decomposed case"
check_pvtp "$top"
"$apps/sphToVTK" -case "$base" -decomposed >"$work/vtk2.log" || fail "sphToVTK -decomposed: $(cat "$work/vtk2.log")"
check_pvtp "$base"
[ ! -e "$base/VTK/damBreak2D_0.vtp" ] || fail "-decomposed wrote the serial file too"
echo "  ok sphToVTK: VTK/damBreak2D_0.pvtp, 3 pieces, in the .pvd"

# sphProbe on the processor folders (no time folder at the top, so without -decomposed too):
# each time's subdomains merged by id, the particles sphReconstruct writes, so its series equal
# those of the case's own folder to the byte.
cat >"$base/system/probeDict" <<'EOT'
FoamFile { version 2.0; format ascii; class dictionary; object probeDict; }
gauges { type waveGauge; phase water; locations (0.3 1.0); stillWaterLevel 0.6; }
probes { type points; fields (p U rho stress); points ((0.2 0.2) (0.5 0.1)); phase water; }
front  { type surfaceFront; phase water; direction (1 0); }
EOT
cp "$base/system/probeDict" "$top/system/"
"$apps/sphProbe" -case "$base" >"$work/probe.log" 2>&1 || fail "sphProbe: $(tail -3 "$work/probe.log")"
"$apps/sphProbe" -case "$top" >"$work/probe2.log" 2>&1 || fail "sphProbe on the processor folders: $(tail -3 "$work/probe2.log")"
grep -q "reading its processor folders" "$work/probe2.log" || fail "sphProbe: no note on the decomposed case"
"$apps/sphProbe" -case "$base" -decomposed -dict system/probeDict >"$work/probe3.log" 2>&1 ||
  fail "sphProbe -decomposed: $(tail -3 "$work/probe3.log")"
series=0
for f in "$base"/postProcessing/{gauges,probes,front}/0/*.dat; do
  g=$top/postProcessing/${f#"$base"/postProcessing/}
  cmp -s "$f" "$g" || fail "sphProbe on the processor folders: $g differs from $f"
  series=$((series + 1))
done
[ "$series" -ge 3 ] || fail "sphProbe wrote $series series"
echo "  ok sphProbe on the processor folders: $series series equal to the case's own"

# More subdomains than occupied cells: a warning, every processor file still written. A
# coarse grid (controlDict's dp 5 times the particles') keeps the files few.
many=$(fresh many "$base")
rm -rf "$many/processor"*
set_key "$many/system/controlDict" dp 0.25
"$apps/sphDecompose" -case "$many" >"$work/cells.log" || fail "sphDecompose at dp 0.25: $(cat "$work/cells.log")"
rm -rf "$many/processor"*
cells=$(sed -nE 's/.* in ([0-9]+) of .* cells of 2h.*/\1/p' "$work/cells.log")
sed -i "s/numberOfSubdomains 3;/numberOfSubdomains $((cells + 2));/" "$many/system/decomposeParDict"
"$apps/sphDecompose" -case "$many" >"$work/many.log" || fail "sphDecompose into $((cells + 2)): $(tail -3 "$work/many.log")"
grep -qE "warning: [0-9]+ of $((cells + 2)) subdomains hold no particle" "$work/many.log" ||
  fail "no warning on empty subdomains: $(tail -3 "$work/many.log")"
[ -s "$many/processor$((cells + 1))/0/particles" ] || fail "the last processor file is missing"
"$apps/sphReconstruct" -case "$many" -force >/dev/null || fail "sphReconstruct of $((cells + 2))"
cmp -s "$many/0/particles" "$base/0/particles" || fail "$((cells + 2)) subdomains reconstruct other bytes"
echo "  ok $((cells + 2)) subdomains for $cells occupied cells: empty files, the same reconstruction"

# Bad dictionaries: one line naming the file and key, nothing written.
bad_case=$(fresh bad "$base")
rm -rf "$bad_case/processor"*
sed -i 's/method             rcb;/method             scotch;/' "$bad_case/system/decomposeParDict"
expect_error method "$bad_case" "decomposeParDict" "'method'" -- sphDecompose
sed -i 's/method             scotch;/method rcb; numberOfSubdomain 2;/' "$bad_case/system/decomposeParDict"
expect_error unknown "$bad_case" "decomposeParDict" "'numberOfSubdomain'" -- sphDecompose
rm "$bad_case/system/decomposeParDict"
expect_error missing "$bad_case" "system/decomposeParDict" -- sphDecompose
expect_error nothing "$bad_case" "no processor folders" "sphDecompose" -- sphReconstruct

# Started by mpirun on 2 ranks: refused (where this machine's OpenMPI can start 2 ranks).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
if command -v mpirun >/dev/null && timeout 30 mpirun -np 2 true >/dev/null 2>&1; then
  status=0
  timeout 60 mpirun -np 2 "$apps/sphDecompose" -case "$base" -force >"$work/mpi.log" 2>&1 || status=$?
  [ "$status" -ne 0 ] || fail "sphDecompose ran on 2 ranks"
  grep -q "runs on one rank, not 2" "$work/mpi.log" || fail "no message on 2 ranks: $(cat "$work/mpi.log")"
  echo "  ok mpirun -np 2 sphDecompose: refused"
else
  echo "  skipped mpirun -np 2: this machine's OpenMPI starts no 2 ranks"
fi
echo "decompose: ok"
