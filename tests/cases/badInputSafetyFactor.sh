#!/usr/bin/env bash
# Bad input to sphSafetyFactor: every case exits 1 with one message naming the file and the
# key, and writes nothing (no postProcessing, no time folder). The base case is
# cases/slopeStability2D at dp 1 m.
# Usage: badInputSafetyFactor.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=badInputSafetyFactor
source "$src/tests/tools/caseLib.sh"
require_tools sphSafetyFactor

base=$work/base
cp -r "$src/cases/slopeStability2D" "$base"
rm -rf "$base"/[0-9]* "$base/postProcessing" "$base"/log.* "$base/constant/wallPatches"
set_key "$base/system/generateDict" dp 1
"$apps/sphGenerate" -case "$base" >"$work/generate.log" 2>&1 || fail "sphGenerate: $(cat "$work/generate.log")"
sf=system/safetyFactorDict
mt=constant/materials

tool=(sphSafetyFactor) # bad NAME EDIT NEEDLE...: tests/tools/caseLib.sh

bad noDict "rm $sf" "$sf"
bad emptyDict ": > $sf" "$sf" "'srfHigh'"
bad unknownKey "echo 'tolerence 0.1;' >> $sf" "$sf" "'tolerence'" "'tolerance'"
bad srfLowAboveHigh "set_key $sf srfLow 3" "$sf" "'srfHigh'"
bad srfLowEqualsHigh "set_key $sf srfLow 2" "$sf" "'srfHigh'"
bad srfHighMissing "sed -i '/^srfHigh/d' $sf" "$sf" "'srfHigh'"
bad srfHighWord "set_key $sf srfHigh large" "$sf" "'srfHigh'" "'large'"
bad toleranceZero "set_key $sf tolerance 0" "$sf" "'tolerance'"
bad endTimeMissing "sed -i '/^endTime/d' $sf" "$sf" "'endTime'"
bad endTimeNegative "set_key $sf endTime -1" "$sf" "'endTime'"
bad thresholdZero "set_key $sf displacementThreshold 0" "$sf" "'displacementThreshold'"
bad heightNegative "set_key $sf height -10" "$sf" "'height'"
bad dampingNegative "set_key $sf damping -1" "$sf" "'damping'"
bad syntax "echo 'srfLow 1' >> $sf" "$sf"
water='water { type water; rho0 1000; c0 30; }'
bad noSoil "echo \"$water\" > $mt" "$mt" "soil"
bad noMaterials "rm $mt" "$mt"
bad noControlDict "rm system/controlDict" "system/controlDict"
bad noParticles "rm -r 0" "startTime"
c=$(fresh badSrfOption "$base")
expect_error badSrfOption "$c" "-srf" -- sphSafetyFactor -srf -1
c=$(fresh badOption "$base")
expect_error badOption "$c" "-srff" -- sphSafetyFactor -srff 2
echo "$me: ok"
