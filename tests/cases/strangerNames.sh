#!/usr/bin/env bash
# Names that become files stay plain, and every tool writes inside the case only
# (share/docs/reliability.md, "A case from someone else"):
#  - a probe, function, material or wall patch named with a path, or a case folder whose name
#    is no plain name for VTK/, is one error naming file, line and key, and nothing is written;
#  - sphGenerate, sphSolve (with an in-run function), sphProbe (with a plot), sphToVTK and
#    sphSafetyFactor (which writes only postProcessing/safetyFactor) run on cases from an
#    empty working folder, with HOME and TMPDIR beside the case: no file appears anywhere but
#    inside the case.
# Usage: strangerNames.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=strangerNames
source "$src/tests/tools/caseLib.sh"
require_tools sphProbe

base=$work/base
make_water_case "$base"
set_key "$base/system/controlDict" endTime 0.03125
"$apps/sphSolve" -case "$base" >"$work/run.log" 2>&1 || fail "the base case does not run: $(cat "$work/run.log")"
cat >"$base/system/probeDict" <<'EOF2'
FoamFile { version 2.0; format ascii; class dictionary; object probeDict; }

points1
{
    type   points;
    fields (p U);
    points ((0.1 0.1));
}
EOF2
mkdir -p "$work/cwd"
cd "$work/cwd"
escaped() { # NAME: nothing named "escaped" beside the cases
  [ -z "$(find "$work" -name 'escaped*' -print -quit)" ] || fail "$1: a tool wrote outside the case"
}

pd=system/probeDict
cd_=system/controlDict
tool=(sphProbe)
bad probePath "sed -i 's|^points1|\"../../escaped\"|' $pd" "$pd:3:" "'../../escaped'" "probe name"
bad probeSlash "sed -i 's|^points1|\"a/b\"|' $pd" "$pd:3:" "'a/b'"
escaped probePath

tool=(sphSolve)
bad functionPath "echo 'functions { \"../escaped\" { type points; fields (p); points ((0.1 0.1)); } }' >> $cd_" \
  "$cd_" "'../escaped'" "function name"
bad patchPath "sed -i 's|^tank|\"../escaped\"|' constant/wallPatches" "constant/wallPatches" "'../escaped'" \
  "wall patch name"
escaped functionPath

tool=(sphGenerate)
bad materialPath "sed -i 's|^water|\"../escaped\"|' constant/materials &&
  sed -i 's|material water;|material \"../escaped\";|' system/generateDict" "constant/materials" "'../escaped'" \
  "material name"
bad wallPath "sed -i 's|wall tank;|wall \"../escaped\";|' system/generateDict" "system/generateDict" \
  "'wall'" "'../escaped'"

# A case folder named with a space: VTK/<case>.pvd would carry it.
odd="$work/odd case"
cp -r "$base" "$odd"
expect_error oddCaseName "$odd" "odd case" "rename the folder" -- sphToVTK

# Every tool's writes, walked: only the case changes.
walk=$work/walk/case
mkdir -p "$work/walk" "$work/home" "$work/tmp"
make_water_case "$walk"
set_key "$walk/system/controlDict" endTime 0.03125
echo 'functions { gauge { type points; fields (p); points ((0.1 0.1)); } }' >>"$walk/system/controlDict"
sed 's/points ((0.1 0.1));/points ((0.1 0.1)); plot yes;/' "$base/system/probeDict" >"$walk/system/probeDict"
touch "$work/walk/marker"
sleep 1 # file times of a second's resolution must tell later writes apart
for run in "sphGenerate" "sphSolve" "sphProbe" "sphToVTK"; do
  HOME=$work/home TMPDIR=$work/tmp "$apps/$run" -case "$walk" >"$walk.$run.log" 2>&1 ||
    fail "walk: $run failed: $(cat "$walk.$run.log")"
done
# sphSafetyFactor on slopeStability2D (dp 1, trials of 0.2 s): its own case.
slope=$work/walk/slope
cp -r "$src/cases/slopeStability2D" "$slope"
rm -rf "$slope"/[0-9]* "$slope/postProcessing" "$slope"/log.* "$slope/constant/wallPatches"
set_key "$slope/system/generateDict" dp 1
set_key "$slope/system/safetyFactorDict" endTime 0.2
"$apps/sphGenerate" -case "$slope" >"$slope.generate.log" 2>&1 || fail "walk: slope: $(cat "$slope.generate.log")"
touch "$work/walk/marker2"
sleep 1
HOME=$work/home TMPDIR=$work/tmp "$apps/sphSafetyFactor" -case "$slope" -srf 1.2 >"$slope.sf.log" 2>&1 ||
  fail "walk: sphSafetyFactor failed: $(cat "$slope.sf.log")"
[ -f "$slope/postProcessing/safetyFactor/0/trials.dat" ] || fail "walk: no trials.dat"
outside=$( (
  find "$work" -newer "$work/walk/marker" \( -type f -o -type d \) ! -path "$walk" ! -path "$walk/*" \
    ! -path "$walk.*.log" ! -path "$work/walk" ! -path "$slope" ! -path "$slope/*" ! -path "$slope.*.log" \
    ! -path "$work/walk/marker2"
  find "$work" -newer "$work/walk/marker2" -path "$slope/*" ! -path "$slope/postProcessing*"
) | head -5)
[ -z "$outside" ] || fail "walk: written outside the case: $outside"
[ -d "$walk/postProcessing/gauge" ] && [ -d "$walk/postProcessing/points1" ] && [ -d "$walk/VTK" ] ||
  fail "walk: the tools did not write what they should: $(ls "$walk" "$walk/postProcessing" 2>&1)"
echo "  ok walk: sphGenerate, sphSolve, sphProbe, sphToVTK, sphSafetyFactor wrote inside the case only"

echo "$me: ok"
