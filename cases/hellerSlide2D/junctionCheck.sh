#!/usr/bin/env bash
# The box's wall particles within dp/2 of a ramp (channel) particle above the water in a written
# state (README.md, "The junction of the braked box and the ramp"); with TRAVEL (m) the box is
# first moved that far down the ramp, (1, -1)/sqrt 2: 0.98 m takes the generated state
# (0/particles) to the braked box. Reads the particle file's header and its position, material,
# mass and density fields (od).
# Usage: bash junctionCheck.sh STATE_FILE [TRAVEL]
file=${1:?usage: bash junctionCheck.sh STATE_FILE [TRAVEL]}
travel=${2:-0}
[ -f "$file" ] || { echo "junctionCheck.sh: no particle file $file" >&2; exit 1; }
head=$(grep -a -b -m1 '^end_header$' "$file" | cut -d: -f1)
start=$((head + 11)) # past "end_header\n"
n=$(grep -a -m1 '^count ' "$file" | cut -d' ' -f2)
read -r box channel < <(grep -a -m1 '^materials ' "$file" |
  awk '{ for (k = 3; k <= NF; k++) { if ($k == "wall:box") b = k - 3; if ($k == "wall:channel") c = k - 3 }
         print b, c }')
[ -n "$box" ] && [ -n "$channel" ] || { echo "junctionCheck.sh: $file has no wall:box or wall:channel" >&2; exit 1; }
# The fields in their header's order, each n values of its components and type.
read -r posAt matAt massAt rhoAt < <(grep -a '^field ' "$file" | awk -v n="$n" -v s="$start" '
  { size = ($3 == "float64" || $3 == "uint64") ? 8 : ($3 == "uint16" ? 2 : 1)
    if ($2 == "position") p = s; if ($2 == "material") m = s
    if ($2 == "mass") ma = s; if ($2 == "density") r = s; s += n * $4 * size }
  END { print p, m, ma, r }')
paste <(od -A n -v -t f8 -w16 -j "$posAt" -N $((n * 16)) "$file") \
      <(od -A n -v -t u2 -w2 -j "$matAt" -N $((n * 2)) "$file") \
      <(od -A n -v -t f8 -w8 -j "$massAt" -N $((n * 8)) "$file") \
      <(od -A n -v -t f8 -w8 -j "$rhoAt" -N $((n * 8)) "$file") |
  awk -v b="$box" -v c="$channel" -v travel="$travel" '
    BEGIN { r = sqrt(0.5) }
    $3 == b { nb++; bx[nb] = $1 + travel * r; by[nb] = $2 - travel * r; dp = sqrt($4 / $5) }
    $3 == c && $1 < 0 && $2 > 0.3 { nc++; cx[nc] = $1; cy[nc] = $2 }
    END {
      dmin = 1e9
      for (i = 1; i <= nb; i++) {
        d = 1e9
        for (k = 1; k <= nc; k++) {
          e = sqrt((bx[i] - cx[k])^2 + (by[i] - cy[k])^2); if (e < d) d = e
        }
        if (d < dmin) dmin = d
        if (d < 0.5 * dp) near++
      }
      printf "dp %.4f: %d of %d box particles within dp/2 of a channel particle; the closest box-channel pair %.3f dp\n",
             dp, near, nb, dmin / dp
    }'
