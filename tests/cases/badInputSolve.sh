#!/usr/bin/env bash
# Bad input to sphSolve (run with -steps 5): every case exits 1 with one message naming the
# file and the key, and writes nothing: no time folder, no log, no postProcessing.
# Usage: badInputSolve.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=badInputSolve
source "$src/tests/tools/caseLib.sh"

base=$work/base
make_water_case "$base"
# One written time besides 0, so that startFrom latestTime has a choice.
cp -r "$base" "$work/run"
"$apps/sphSolve" -case "$work/run" -steps 5 >"$work/run.log" 2>&1 || fail "the base case does not run: $(cat "$work/run.log")"
latest=$("$check" "$work/run" | tail -1 | sed -E 's/.*latest ([^ ]+) step.*/\1/')
[ -n "$latest" ] && [ -s "$work/run/$latest/particles" ] || fail "-steps 5 wrote no time"
cp -r "$work/run/$latest" "$base/$latest"
cd_=system/controlDict
mt=constant/materials
wp=constant/wallPatches
p0=0/particles
pl=$latest/particles

tool=(sphSolve -steps 5) # bad NAME EDIT NEEDLE...: tests/tools/caseLib.sh
# Flips one byte of FILE at OFFSET (in the binary arrays: a checksum must catch it).
flip() { # FILE OFFSET
  local byte
  byte=$(od -An -tu1 -j "$2" -N1 "$1" | tr -d ' ')
  printf "$(printf '\\%03o' $(((byte + 1) % 256)))" | dd of="$1" bs=1 seek="$2" conv=notrunc status=none
}
export -f flip

# system/controlDict: keys, types, values.
bad unknownKey "echo 'endTme 1;' >> $cd_" "$cd_" "'endTme'" "'endTime'"
bad wrongType "set_key $cd_ endTime soon" "$cd_" "'endTime'" "'soon'"
bad startFromChoice "set_key $cd_ startFrom latest" "$cd_" "'startFrom'" "'latest'"
bad integratorChoice "set_key $cd_ integrator euler" "$cd_" "'integrator'" "'euler'"
bad kernelChoice "echo 'kernel gauss;' >> $cd_" "$cd_" "'kernel'" "'gauss'"
bad writeIntervalZero "set_key $cd_ writeInterval 0" "$cd_" "'writeInterval'"
bad writeIntervalNegative "set_key $cd_ writeInterval -0.1" "$cd_" "'writeInterval'"
bad endBeforeStart "set_key $cd_ endTime 0" "$cd_" "'endTime'"
bad dpNegative "echo 'dp -0.05;' >> $cd_" "$cd_" "'dp'"
bad dpZero "echo 'dp 0;' >> $cd_" "$cd_" "'dp'"
bad CFLTooLarge "set_key $cd_ CFL 2" "$cd_" "'CFL'"
bad CFLWord "set_key $cd_ CFL small" "$cd_" "'CFL'"
bad subCyclingSymplectic "echo 'soilSubCycling yes;' >> $cd_" "$cd_" "'soilSubCycling'" "leapfrog"
bad dimensionMismatch "echo 'dimension 3;' >> $cd_" "$cd_" "'dimension'"
bad domainInverted "echo 'domain { min (1 1); max (0 0); }' >> $cd_" "$cd_" "'max'"
bad functionType "echo 'functions { f1 { type gauge; } }' >> $cd_" "$cd_" "'type'" "'gauge'"
bad functionKey "echo 'functions { f1 { type points; fields (p); points ((0.1 0.1)); intervl 0.01; } }' >> $cd_" "$cd_" "'intervl'"
bad noStartTime "set_key $cd_ startFrom startTime; set_key $cd_ startTime 0.0625" "$cd_" "startTime 0.0625"
bad syntax "echo 'endTime 0.2' >> $cd_" "$cd_" "'endTime'"
bad noControlDict "rm $cd_" "$cd_"
bad emptyControlDict ": > $cd_" "$cd_" "'endTime'"

# constant/materials: densities, the sound speed, soil moduli and angles.
bad materialUnknownKey "sed -i 's/gamma 7;/gamma 7; rho 1000;/' $mt" "$mt" "'rho'"
bad rho0Negative "sed -i 's/rho0  1000;/rho0 -1000;/' $mt" "$mt" "'rho0'"
bad rho0Zero "sed -i 's/rho0  1000;/rho0 0;/' $mt" "$mt" "'rho0'"
bad c0Word "sed -i 's/c0    30;/c0 thirty;/' $mt" "$mt" "'c0'" "'thirty'"
bad c0Missing "sed -i '/c0    30;/d' $mt" "$mt" "'c0'"
bad alphaNegative "sed -i 's/alpha 0.02;/alpha -1;/' $mt" "$mt" "'alpha'"
soil() { echo "soil { type druckerPrager; rho ${1:-2000}; E ${2:-1e6}; nu ${3:-0.3}; c 0; phi ${4:-30}; psi 0; }"; }
export -f soil
bad soilENegative "soil 2000 -1e6 >> $mt" "$mt" "'E'"
bad soilEZero "soil 2000 0 >> $mt" "$mt" "'E'"
bad soilRhoZero "soil 0 >> $mt" "$mt" "'rho'"
bad soilNuHalf "soil 2000 1e6 0.5 >> $mt" "$mt" "'nu'"
bad soilPhi90 "soil 2000 1e6 0.3 90 >> $mt" "$mt" "'phi'"
bad noMaterials "rm $mt" "$mt"
bad emptyMaterials ": > $mt" "$mt"

# constant/g and constant/wallPatches.
bad gMissingKey "echo 'gravity (0 -9.81);' > constant/g" "constant/g" "'g'"
bad gWrongType "echo 'g down;' > constant/g" "constant/g" "'g'"
bad gWrongSize "echo 'g (0 -9.81 0 0);' > constant/g" "constant/g" "'g'"
bad noG "rm constant/g" "constant/g"
bad emptyG ": > constant/g" "constant/g" "'g'"
bad wallSlipChoice "sed -i 's/slip noSlip;/slip glued;/' $wp" "$wp" "'slip'"
bad wallUnknownKey "sed -i 's/slip noSlip;/slip noSlip; friction 3;/' $wp" "$wp" "'friction'"

# Particle files: the start time's and the latest time's.
bad noParticles "set_key $cd_ startFrom startTime; rm $p0" "$cd_" "startTime 0"
bad emptyParticles "set_key $cd_ startFrom startTime; : > $p0" "$p0" "empty"
bad truncatedParticles "set_key $cd_ startFrom startTime; truncate -s 3000 $p0" "$p0" "truncated"
bad truncatedHeader "set_key $cd_ startFrom startTime; truncate -s 40 $p0" "$p0" "truncated"
bad trailingBytes "set_key $cd_ startFrom startTime; echo extra >> $p0" "$p0" "trailing"
bad flippedByte "set_key $cd_ startFrom startTime; flip $p0 3000" "$p0" "checksum"
bad headerCount "set_key $cd_ startFrom startTime; sed -i '1,10s/^count [0-9]*/count 99999999/' $p0" "$p0" "count"
bad headerVersion "set_key $cd_ startFrom startTime; sed -i '1s/^sphParticles 1/sphParticles 7/' $p0" "$p0" "version"
bad foreignFile "set_key $cd_ startFrom startTime; cp $cd_ $p0" "$p0" "not a particle file"
bad latestTruncated "truncate -s 3000 $pl" "$pl" "truncated"
bad latestFlipped "flip $pl 5000" "$pl" "checksum"
bad latestEmpty ": > $pl" "$pl" "empty"

# A case that does not exist; an option of the wrong type.
c=$(fresh options "$base")
expect_error stepsWord "$c" "-steps" -- sphSolve -steps many
expect_error threadsZero "$c" "-threads" -- sphSolve -threads 0 -steps 5
status=0
"$apps/sphSolve" -case "$work/nowhere" >/dev/null 2>"$work/nowhere.err" || status=$?
[ "$status" -eq 1 ] && grep -q "nowhere" "$work/nowhere.err" || fail "missing case: $(cat "$work/nowhere.err")"

echo "$me: ok"
