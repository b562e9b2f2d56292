#!/usr/bin/env bash
# A Heller-Hager sweep: the case run for a list of (h, V_box, slide mass) triples, each from
# this case as template, and one table of what Heller & Hager (2010) predict from each run's
# simulated slide against what the run's wave gauges read (hellerWave.sh).
#
#   bash hellerSweep.sh [-dp DP] [-threads N] [-porous D] "h,V_box,m" ["h,V_box,m" ...]
#
# -porous D: the slide porous (constant/materials `type porous`, porosity 0.373 of Heller's
# granulate, grains of diameter D m) instead of the case's impermeable coupling.
# h the still-water depth (m), V_box the box's speed where its flap opens (m/s), m the slide's
# mass per unit width (kg/m; the slide keeps its 0.600 m length and bulk density 1720 kg/m^3,
# so its thickness is m / (1720 x 0.6)). The box accelerates uniformly over the same 0.915 m
# to V_box and brakes in 0.04 s; each run lasts 2.3 s after the flap opens (the crest reaches
# the last gauge at 4 m). Runs go to
# sweep/<h>_<V_box>_<m>/ inside this case (a finished run is reused: delete it to rerun);
# the table, sweep/table.txt, has per run: V_s, s, P, a_M and x_M simulated and by the
# equations, and a(x) simulated/equation at the gauges at 2, 3 and 4 m from x_M on.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
dp=0.02 threads=1 porous=
while [ $# -gt 0 ]; do
  case $1 in
    -dp) dp=$2; shift 2 ;;
    -porous) porous=$2; shift 2 ;;
    -threads) threads=$2; shift 2 ;;
    -h|-help) sed -n '2,18p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
[ $# -gt 0 ] || { echo "hellerSweep: give at least one triple h,V_box,m (e.g. 0.3,3.25,121.8)" >&2; exit 1; }
. "${SPH_DIR:-$here/../..}/share/scripts/RunFunctions"
mkdir -p "$here/sweep"
tag=${porous:+_porous$porous}
table=$here/sweep/table$tag.txt
printf "%-6s %-6s %-7s | %-6s %-7s %-6s | %-7s %-7s | %-6s %-6s | %s\n" h V_box m V_s s P a_M a_M,eq x x_M,eq \
  "a(x) sim/eq at 2, 3, 4 m" > "$table"
for triple in "$@"; do
  IFS=, read -r h vbox m <<< "$triple"
  [ -n "${m:-}" ] || { echo "hellerSweep: '$triple' is not h,V_box,m" >&2; exit 1; }
  s=$(awk -v m="$m" 'BEGIN { printf "%.4f", m / (1720 * 0.6) }')
  run=$here/sweep/${h}_${vbox}_${m}$tag
  if [ ! -s "$run/wave.log" ]; then
    rm -rf "$run"
    mkdir -p "$run"
    cp -r "$here/system" "$here/constant" "$here/geometry" "$run/"
    rm -f "$run/constant/wallPatches"
    [ -z "$porous" ] || sed -i "s/water-gravel {[^}]*}/water-gravel { type porous; porosity 0.373; grainDiameter $porous; }/" \
      "$run/constant/materials"
    # The geometry's depth and slide thickness; the gauges' and the slide probe's still water.
    sed -i "s/^h = .*;/h = $h;/; s/^s = .*;/s = $s;/" "$run/geometry/"*.geo
    sed -i "s/^dp .*/dp            $dp;/; s/^latticeOrigin .*/latticeOrigin ($(awk -v d="$dp" 'BEGIN { print d / 2 }') 0);/" \
      "$run/system/generateDict"
    # The box reaches V_box after 0.915 m: at t1 = 2 x 0.915 / V_box.
    read -r t1 vc < <(awk -v v="$vbox" 'BEGIN { printf "%.6f %.5f\n", 1.83 / v, v * sqrt(0.5) }')
    sed -i "s/stillWaterLevel *[0-9.]*;/stillWaterLevel $h;/; s/origin (0 [0-9.]*);/origin (0 $h);/" \
      "$run/system/controlDict"
    sed -i "s/^endTime .*/endTime       $(awk -v t="$t1" 'BEGIN { print t + 2.3 }');/" "$run/system/controlDict"
    printf "# the box: to V_box = %s m/s at t1 = %s s, braked in 0.04 s (hellerSweep.sh)\n0 0 0\n%s %s -%s\n%s 0 0\n" \
      "$vbox" "$t1" "$t1" "$vc" "$vc" "$(awk -v t="$t1" 'BEGIN { print t + 0.04 }')" > "$run/constant/boxMotion.dat"
    # The flap: with the box to t1, then lifted at 8 m/s normal to the ramp while it keeps
    # V_box down it (constant/flapMotion.dat).
    read -r fx fy < <(awk -v v="$vbox" 'BEGIN { r = sqrt(0.5); printf "%.5f %.5f\n", (v + 8) * r, (8 - v) * r }')
    printf "# the flap: with the box to t1, then lifted (hellerSweep.sh)\n0 0 0\n%s %s -%s\n%s %s %s\n%s %s %s\n%s 0 0\n" \
      "$t1" "$vc" "$vc" "$(awk -v t="$t1" 'BEGIN { print t + 0.01 }')" "$fx" "$fy" \
      "$(awk -v t="$t1" 'BEGIN { print t + 0.05 }')" "$fx" "$fy" "$(awk -v t="$t1" 'BEGIN { print t + 0.06 }')" \
      > "$run/constant/flapMotion.dat"
    echo "hellerSweep: h $h m, V_box $vbox m/s, m $m kg/m (s $s m)${porous:+, porous d $porous m} in $run"
    (cd "$run" && runApplication sphGenerate && OMP_NUM_THREADS=$threads runApplication sphSolve)
    bash "$here/hellerWave.sh" "$run" 100 "$h" "$(awk -v s="$s" 'BEGIN { print 0.6 * s }')" > "$run/wave.log" 2>&1 || true
  fi
  awk -v h="$h" -v vb="$vbox" -v m="$m" '/^summary:/ {
      for (i = 2; i < NF; i += 2) f[$i] = $(i + 1)
      ax = ""; for (i = 2; i <= NF; i++) if ($i ~ /^a\(/) ax = ax " " $(i + 1)
      printf "%-6s %-6s %-7s | %-6s %-7s %-6s | %-7s %-7s | %-6s %-6s |%s\n", h, vb, m, f["V_s"], f["s"], f["P"], f["aM"], f["aM_eq"], f["x"], f["xM_eq"], ax
      found = 1 }
    END { if (!found) printf "%-6s %-6s %-7s | no result: see wave.log\n", h, vb, m }' "$run/wave.log" >> "$table"
done
cat "$table"
