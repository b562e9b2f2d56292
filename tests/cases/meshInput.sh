#!/usr/bin/env bash
# Meshes made elsewhere are input like any geometry (share/docs/sphGenerate.md, "Geometry"):
#  - tank2D meshed by gmsh's own command line (gmsh -2) generates the particles the .geo does;
#  - a box meshed by gmsh -3 generates its exact lattice count in 3D;
#  - a terrain block given as STL (tests/tools/terrainStl.awk), closed into a volume by a
#    .geo (Surface Loop, Volume), fills its volume (within 2%).
# Skipped (passing) without the gmsh command.
# Usage: meshInput.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
me=meshInput
source "$src/tests/tools/caseLib.sh"
command -v gmsh >/dev/null || {
  echo "$me: skipped (no gmsh command)"
  exit 0
}
gd=system/generateDict
in_all() { grep -oE '\(([0-9]+) in all\)' "$1" | grep -oE '[0-9]+'; }

# 2D: the .msh of gmsh -2 against the .geo.
base=$work/base
make_generate_case "$base"
c=$(fresh msh2D "$base")
gmsh -2 "$c/geometry/tank2D.geo" -o "$c/geometry/tank2D.msh" >"$work/gmsh2D.log" 2>&1 ||
  fail "gmsh -2: $(tail -3 "$work/gmsh2D.log")"
set_key "$c/$gd" geometry '"geometry/tank2D.msh"'
"$apps/sphGenerate" -case "$c" >"$work/msh2D.log" 2>&1 || fail "msh2D: $(cat "$work/msh2D.log")"
[ "$(in_all "$work/msh2D.log")" = "$(in_all "$base.generate.log")" ] ||
  fail "msh2D: $(in_all "$work/msh2D.log") particles from the .msh, $(in_all "$base.generate.log") from the .geo"
echo "  ok msh2D: $(in_all "$work/msh2D.log") particles, as from the .geo"

# A 3D case folder: water in GEOMETRY, nothing else.
make_3d_case() { # DIR GEOMETRY DP
  mkdir -p "$1/system" "$1/constant" "$1/geometry"
  echo 'g (0 0 -9.81);' >"$1/constant/g"
  echo 'water { type water; rho0 1000; c0 30; }' >"$1/constant/materials"
  echo "geometry \"$2\"; dp $3; dimension 3; regions { water { material water; } }" >"$1/$gd"
}

# 3D: a 0.4 x 0.3 x 0.2 box meshed by gmsh -3: (0.4/0.05)(0.3/0.05)(0.2/0.05) = 192 particles.
c=$work/msh3D
make_3d_case "$c" geometry/box.msh 0.05
printf 'SetFactory("OpenCASCADE");\nBox(1) = {0, 0, 0, 0.4, 0.3, 0.2};\nPhysical Volume("water") = {1};\n' \
  >"$c/geometry/box.geo"
gmsh -3 "$c/geometry/box.geo" -o "$c/geometry/box.msh" >"$work/gmsh3D.log" 2>&1 ||
  fail "gmsh -3: $(tail -3 "$work/gmsh3D.log")"
rm "$c/geometry/box.geo"
"$apps/sphGenerate" -case "$c" >"$work/msh3D.log" 2>&1 || fail "msh3D: $(cat "$work/msh3D.log")"
[ "$(in_all "$work/msh3D.log")" = 192 ] || fail "msh3D: $(in_all "$work/msh3D.log") particles, not 192"
echo "  ok msh3D: 192 particles"

# STL: a terrain block of volume 0.5 m^3 at dp 0.05: 4000 particles.
c=$work/stl
make_3d_case "$c" geometry/terrain.geo 0.05
awk -f "$src/tests/tools/terrainStl.awk" >"$c/geometry/terrain.stl"
printf 'Merge "terrain.stl";\nSurface Loop(1) = {1};\nVolume(1) = {1};\nPhysical Volume("water") = {1};\n' \
  >"$c/geometry/terrain.geo"
"$apps/sphGenerate" -case "$c" >"$work/stl.log" 2>&1 || fail "stl: $(cat "$work/stl.log")"
n=$(in_all "$work/stl.log")
awk -v n="$n" 'BEGIN { exit !(n > 3920 && n < 4080) }' || fail "stl: $n particles, not 4000 within 2%"
echo "  ok stl: $n particles for 4000"

echo "$me: ok"
