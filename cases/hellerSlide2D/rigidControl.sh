#!/usr/bin/env bash
# The rigid control of a finished run: the slide replaced by a rigid block of its shape (a
# prescribed-motion wall region) that moves with the simulated slide's centroid velocity
# (postProcessing/slide/0/centroid.dat), in the same channel. Its wave beside the granular
# slide's says how much of the wave a piston of the slide's kinematics makes. The block
# passes through the ramp and the floor where the centroid's path turns (walls do not meet
# walls); what it pushes is the water.
#   bash rigidControl.sh [RUN_DIR=.]    # RUN_DIR: this case, or a copy of it, after its run
# Writes RUN_DIR/rigidControl/ (a case) and prints the largest elevation at each gauge of
# both runs.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
run=$(cd "${1:-.}" && pwd)
centroid=$run/postProcessing/slide/0/centroid.dat
[ -s "$centroid" ] || { echo "rigidControl: no $centroid (run the case first)" >&2; exit 1; }
. "${SPH_DIR:-$here/../..}/share/scripts/RunFunctions"
c=$run/rigidControl
rm -rf "$c"
mkdir -p "$c"
cp -r "$run/system" "$run/constant" "$run/geometry" "$c/"
rm -f "$c/constant/wallPatches"
awk 'BEGIN { print "# the slide centroid'"'"'s velocity of the granular run: t U_x U_y" }
     !/^#/ && NF > 6 { print $1, $6, $7 }' "$centroid" > "$c/constant/slideMotion.dat"
sed -i 's|^    slide .*|    slide   { wall slide; slip freeSlip; motion { type table; file "constant/slideMotion.dat"; quantity velocity; } }|' \
  "$c/system/generateDict"
# The box and flap have nothing to carry; the block goes below the floor.
awk '/^    (box|flap) / { print "    " $1 " ignore;"; skip = 1 } skip { if (/} }$/) skip = 0; next } { print }' \
  "$c/system/generateDict" > "$c/gd" &&
  mv "$c/gd" "$c/system/generateDict"
awk '/^    slide$/ { skip = 1 } skip { if (/^    }$/) skip = 0; next } /^    mixing / { next } { print }' \
  "$c/system/controlDict" > "$c/cd" && mv "$c/cd" "$c/system/controlDict"
sed -i 's/^domain { min (\([-0-9.]*\) [-0-9.]*);/domain { min (\1 -1.0);/' "$c/system/controlDict"
(cd "$c" && runApplication sphGenerate && runApplication sphSolve)
largest() {
  awk '/^# Probe/ { x[++n] = $4; gsub(/[(]/, "", x[n]) }
       !/^#/ && NF > 1 { for (k = 2; k <= NF; k++) if ($k != "nan" && (!((k - 1) in a) || $k > a[k - 1])) a[k - 1] = $k }
       END { for (k = 1; k <= n; k++) printf "%s %s\n", x[k], (k in a) ? a[k] : "dry" }' "$1/postProcessing/waves/0/eta.dat"
}
echo "gauge x (m), largest elevation (m): granular slide, rigid control"
join <(largest "$run") <(largest "$c") | awk '{ printf "  %5.2f  %.4f  %.4f\n", $1, $2, $3 }'
