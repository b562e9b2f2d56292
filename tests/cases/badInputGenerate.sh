#!/usr/bin/env bash
# Bad input to sphGenerate: every case exits 1 with one message naming the file and the key
# (or group), and leaves the case as it was: the base case already holds 0/particles and
# constant/wallPatches from a good run, which must not be overwritten.
# Usage: badInputGenerate.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=badInputGenerate
source "$src/tests/tools/caseLib.sh"

base=$work/base
make_generate_case "$base"
[ -s "$base/0/particles" ] || fail "the base case has no 0/particles"
gd=system/generateDict
mt=constant/materials

tool=(sphGenerate) # bad NAME EDIT NEEDLE...: tests/tools/caseLib.sh

# Keys and types.
bad unknownKey "echo 'spacing 0.01;' >> $gd" "$gd" "'spacing'"
bad misspeltKey "sed -i 's/^dp .*/dq 0.05;/' $gd" "$gd" "'dp'" "'dq'"
bad dpNotANumber "set_key $gd dp fine" "$gd" "'dp'" "'fine'"
bad dimensionWord "set_key $gd dimension two" "$gd" "'dimension'"
bad latticeChoice "set_key $gd lattice hexagon" "$gd" "'lattice'" "hexagon"
bad regionNotDict "sed -i 's/soil  { material soil; }/soil soil;/' $gd" "$gd" "'soil'"
bad layersWord "sed -i 's/layers 3;/layers three;/' $gd" "$gd" "'layers'"
bad layersZero "sed -i 's/layers 3;/layers 0;/' $gd" "$gd" "'layers'"
bad slipChoice "sed -i 's/slip noSlip;/slip sticky;/' $gd" "$gd" "'slip'" "sticky"
bad frictionAngle90 "sed -i 's/frictionAngle 20;/frictionAngle 90;/' $gd" "$gd" "'frictionAngle'"
bad unknownMaterial "sed -i 's/material soil;/material sand;/' $gd" "sand"
bad materialKey "sed -i 's/^    E .*/    Young 1e6;/' $mt" "$mt" "'E'"
bad materialType "sed -i 's/type druckerPrager;/type mohrCoulomb;/' $mt" "$mt" "'type'" "mohrCoulomb"
bad gVectorSize "echo 'g (0 -9.81 0 1);' > constant/g" "constant/g" "'g'"
bad gScalar "echo 'g -9.81;' > constant/g" "constant/g" "'g'"
bad controlHFactor "echo 'hFactor -1;' > system/controlDict" "system/controlDict" "'hFactor'"
bad controlDimension "echo 'dimension 3;' > system/controlDict" "system/controlDict" "'dimension'"
bad syntaxBrace "sed -i 's/^regions/regions {/' $gd" "$gd"
bad syntaxSemicolon "sed -i 's/^dp .*/dp 0.05/' $gd" "$gd"

# Numbers out of range: dp, densities, E, nu, phi.
bad dpNegative "set_key $gd dp -0.05" "$gd" "'dp'"
bad dpZero "set_key $gd dp 0" "$gd" "'dp'"
bad rho0Zero "sed -i 's/rho0  1000;/rho0 0;/' $mt" "$mt" "'rho0'"
bad rho0Negative "sed -i 's/rho0  1000;/rho0 -1000;/' $mt" "$mt" "'rho0'"
bad rhoNegative "sed -i 's/rho  2000;/rho -2000;/' $mt" "$mt" "'rho'"
bad rhoZero "sed -i 's/rho  2000;/rho 0;/' $mt" "$mt" "'rho'"
bad ENegative "sed -i 's/E    1e6;/E -1e6;/' $mt" "$mt" "'E'"
bad EZero "sed -i 's/E    1e6;/E 0;/' $mt" "$mt" "'E'"
bad nuHalf "sed -i 's/nu   0.3;/nu 0.5;/' $mt" "$mt" "'nu'"
bad nuAboveHalf "sed -i 's/nu   0.3;/nu 0.7;/' $mt" "$mt" "'nu'"
bad phi90 "sed -i 's/phi  30;/phi 90;/' $mt" "$mt" "'phi'"
bad phiAbove90 "sed -i 's/phi  30;/phi 120;/' $mt" "$mt" "'phi'"
bad psiAbovePhi "sed -i 's/psi  0;/psi 40;/' $mt" "$mt" "'psi'"
bad cNegative "sed -i 's/c    0;/c -5;/' $mt" "$mt" "'c'"
bad c0Zero "sed -i 's/c0    30;/c0 0;/' $mt" "$mt" "'c0'"

# Missing and empty files.
bad noGenerateDict "rm $gd" "$gd"
bad emptyGenerateDict ": > $gd" "$gd" "'geometry'"
bad noMaterials "rm $mt" "$mt"
bad emptyMaterials ": > $mt" "$mt"
bad noG "rm constant/g" "constant/g"
bad emptyG ": > constant/g" "constant/g" "'g'"
bad noGeometry "rm geometry/tank2D.geo" "geometry/tank2D.geo"
bad emptyGeometry ": > geometry/tank2D.geo" "geometry/tank2D.geo"
bad corruptGeometry "echo 'Point(1) = {0, 0 ;;; garbage' > geometry/tank2D.geo" "geometry/tank2D.geo"

# A gmsh file without the named groups: the generateDict and the missing group are named.
bad noPhysicalGroups "sed -i '/^Physical/d' geometry/tank2D.geo" "$gd" "geometry/tank2D.geo" "'water'"
bad groupMissing "sed -i '/^Physical Surface(\"soil\")/d' geometry/tank2D.geo" "$gd" "'soil'"

# Pore water (share/docs/sphGenerate.md, "Pore water"): saturated soil needs waterLevel, a
# porous coupling and dp in controlDict; no water above the still water's surface.
sat="sed -i 's/material soil; }/material soil; saturated yes; }/' $gd"
porous="echo 'interactions { water-soil { type porous; porosity 0.4; grainDiameter 0.001; } }' >> $mt"
dp="echo 'dp 0.05;' > system/controlDict"
bad saturatedNoLevel "$sat" "$gd" "'saturated'" "waterLevel"
bad saturatedNotPorous "$sat && $dp && set_key $gd waterLevel 0.4" "$gd" "'saturated'" "virtualProperties"
bad saturatedNoDp "$sat && $porous && set_key $gd waterLevel 0.4" "system/controlDict" "dp 0.05"
bad saturatedOtherDp "$sat && $porous && set_key $gd waterLevel 0.4 && echo 'dp 0.02;' > system/controlDict" "system/controlDict" "'dp'" "0.02"
bad waterAboveLevel "$sat && $porous && $dp && set_key $gd waterLevel 0.3" "$gd" "'waterLevel'" "above"
bad porousBelowLevel "$porous && set_key $gd waterLevel 0.4" "$gd" "regions/soil" "saturated yes"

# A case folder that does not exist, an unknown option.
status=0
"$apps/sphGenerate" -case "$work/nowhere" >/dev/null 2>"$work/nowhere.err" || status=$?
[ "$status" -eq 1 ] && grep -q "nowhere" "$work/nowhere.err" || fail "missing case: $(cat "$work/nowhere.err")"
c=$(fresh option "$base")
expect_error badOption "$c" "-dpp" -- sphGenerate -dpp 0.1

echo "$me: ok"
