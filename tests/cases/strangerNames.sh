#!/usr/bin/env bash
# Names that become files stay plain, and every tool writes inside the case only
# (share/docs/reliability.md, "A case from someone else"):
#  - a probe, function, material or wall patch named with a path, or a case folder whose name
#    is no plain name for VTK/, is one error naming file, line and key, and nothing is written;
#  - sphGenerate, sphSolve (with an in-run function), sphProbe (with a plot) and sphToVTK run
#    on a case from an empty working folder, with HOME and TMPDIR beside the case: no file
#    appears anywhere but inside the case.
# Usage: strangerNames.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=strangerNames
source "$src/tests/tools/caseLib.sh"
[ -x "$apps/sphProbe" ] || fail "$apps/sphProbe is not built"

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
outside=$(find "$work" -newer "$work/walk/marker" \( -type f -o -type d \) \
  ! -path "$walk" ! -path "$walk/*" ! -path "$walk.*.log" ! -path "$work/walk" | head -5)
[ -z "$outside" ] || fail "walk: written outside the case: $outside"
[ -d "$walk/postProcessing/gauge" ] && [ -d "$walk/postProcessing/points1" ] && [ -d "$walk/VTK" ] ||
  fail "walk: the tools did not write what they should: $(ls "$walk" "$walk/postProcessing" 2>&1)"
echo "  ok walk: sphGenerate, sphSolve, sphProbe, sphToVTK wrote inside the case only"

echo "$me: ok"
