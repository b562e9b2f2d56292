#!/usr/bin/env bash
# Bad input to sphProbe: system/probeDict keys, types, missing and empty files, bad particle
# files. Each exits 1 with one message naming the file and key, and leaves the case as it
# was: the base case was probed once already, so postProcessing/ holds series that must keep
# their bytes. Skipped (passing) while apps/sphProbe.cpp does not exist.
# Usage: badInputProbe.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=badInputProbe
if [ ! -f "$src/apps/sphProbe.cpp" ]; then
  echo "$me: skipped (no sphProbe yet)"
  exit 0
fi
source "$src/tests/tools/caseLib.sh"
require_tools sphProbe

base=$work/base
make_water_case "$base"
set_key "$base/system/controlDict" endTime 0.0625
"$apps/sphSolve" -case "$base" >"$work/run.log" 2>&1 || fail "the base case does not run: $(cat "$work/run.log")"
cat >"$base/system/probeDict" <<'EOF'
FoamFile { version 2.0; format ascii; class dictionary; object probeDict; }

points1
{
    type   points;
    fields (p U);
    points ((0.1 0.1) (0.2 0.05));
}
EOF
"$apps/sphProbe" -case "$base" >"$work/probe.log" 2>&1 || fail "sphProbe fails on the base case: $(cat "$work/probe.log")"
[ -d "$base/postProcessing/points1" ] || fail "no postProcessing/points1"

tool=(sphProbe) # bad NAME EDIT NEEDLE...: tests/tools/caseLib.sh
pd=system/probeDict

bad unknownKey "sed -i 's/type   points;/type points; intervall 0.1;/' $pd" "$pd" "'intervall'"
bad misspeltKey "sed -i 's/fields (p U);/fieldz (p U);/' $pd" "$pd" "'fields'"
bad wrongType "sed -i 's/points ((0.1 0.1) (0.2 0.05));/points 3;/' $pd" "$pd" "'points'"
bad unknownType "sed -i 's/type   points;/type   pointz;/' $pd" "$pd" "'type'" "'pointz'"
bad unknownField "sed -i 's/fields (p U);/fields (p vorticity);/' $pd" "$pd" "'fields'" "vorticity"
bad notADict "echo 'points2 3;' >> $pd" "$pd" "'points2'"
bad syntax "echo 'points2 { type points' >> $pd" "$pd"
bad noProbeDict "rm $pd" "$pd"
bad controlDp "echo 'dp -1;' >> system/controlDict" "system/controlDict" "'dp'"
bad firstTruncated "truncate -s 3000 0/particles" "0/particles" "truncated"
bad firstEmpty ": > 0/particles" "0/particles" "empty"

# An empty probeDict is refused (it was once accepted silently).
c=$(fresh emptyProbeDict "$base")
: >"$c/$pd"
if "$apps/sphProbe" -case "$c" >"$work/empty.out" 2>&1; then
  fail "emptyProbeDict: sphProbe accepted an empty system/probeDict (exit 0)"
else
  grep -q "$pd" "$work/empty.out" || fail "emptyProbeDict: the message lacks the file: $(cat "$work/empty.out")"
fi
# A bad later time: the complete series of an earlier sphProbe run stays as it was (the files
# are staged and committed only when every time has been sampled).
bad laterTruncated "truncate -s 3000 0.03125/particles" "0.03125/particles" "truncated"

echo "$me: ok"
