#!/usr/bin/env bash
# Generation benchmark (share/docs/reliability.md, "Generation benchmark"): a water box with
# wall layers along its floor and sides, 2D (1 m x 1 m) and 3D (1 m^3), generated at the
# particle counts given; prints sphGenerate's meshing, filling and writing times, the wall
# time and the peak memory per particle. The cases live in a scratch folder.
#
#   share/scripts/benchmarkGenerate.sh [-b BUILD_DIR] [-d "2 3"] [-n "1e6 1e7"] [-m MESHSIZE]
#
# -m gives generateDict's meshSize (default: sphGenerate's own).
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$src/build
dims="2 3"
counts="1e6 1e7"
meshSize=""
while getopts "b:d:n:m:" o; do
  case $o in
  b) build=$OPTARG ;;
  d) dims=$OPTARG ;;
  n) counts=$OPTARG ;;
  m) meshSize=$OPTARG ;;
  *) sed -n '2,9p' "$0" >&2; exit 2 ;;
  esac
done
[ -x "$build/apps/sphGenerate" ] || { echo "benchmarkGenerate: $build/apps/sphGenerate not built" >&2; exit 2; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

make_case() { # DIR DIM DP
  local dir=$1 dim=$2 dp=$3
  mkdir -p "$dir/system" "$dir/constant" "$dir/geometry"
  echo 'g (0 -9.81 0);' >"$dir/constant/g"
  [ "$dim" = 3 ] && echo 'g (0 0 -9.81);' >"$dir/constant/g"
  echo 'water { type water; rho0 1000; c0 30; }' >"$dir/constant/materials"
  if [ "$dim" = 2 ]; then
    cat >"$dir/geometry/box.geo" <<'GEO'
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Surface("water") = {1};
Physical Curve("tank") = {1, 2, 4};
Physical Curve("top") = {3};
GEO
  else
    cat >"$dir/geometry/box.geo" <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Physical Volume("water") = {1};
Physical Surface("tank") = {1, 2, 3, 4, 5};
Physical Surface("top") = {6};
GEO
  fi
  cat >"$dir/system/generateDict" <<DICT
geometry "geometry/box.geo"; dp $dp; dimension $dim;
${meshSize:+meshSize $meshSize;}
regions { water { material water; } tank { wall tank; } top ignore; }
DICT
}

printf '%-4s %-10s %-10s %-10s %9s %9s %9s %9s %9s %12s\n' dim particles dp meshSize survey_s mesh_s fill_s write_s wall_s "bytes/part"
for dim in $dims; do
  for n in $counts; do
    dp=$(awk -v n="$n" -v d="$dim" 'BEGIN { printf "%.6g", (1 / n) ^ (1 / d) }')
    dir=$scratch/box${dim}D_$n
    make_case "$dir" "$dim" "$dp"
    log=$dir.log
    /usr/bin/time -f "%e %M" -o "$dir.time" "$build/apps/sphGenerate" -case "$dir" >"$log" 2>&1 ||
      { echo "benchmarkGenerate: sphGenerate failed: $(tail -3 "$log")" >&2; exit 1; }
    read -r wall rss <"$dir.time"
    total=$(grep -oE '\(([0-9]+) in all\)' "$log" | grep -oE '[0-9]+')
    read -r mesh survey size fill write < <(sed -nE 's/^meshed .* in ([0-9.]+) s \(survey ([0-9.]+) s, elements of ([0-9.e+-]+) m.*particles in ([0-9.]+) s, written in ([0-9.]+) s.*/\1 \2 \3 \4 \5/p' "$log")
    printf '%-4s %-10s %-10s %-10s %9s %9s %9s %9s %9s %12.0f\n' "$dim" "$total" "$dp" "$size" "$survey" "$mesh" "$fill" "$write" \
      "$wall" "$(awk -v r="$rss" -v n="$total" 'BEGIN { print r * 1024 / n }')"
  done
done
