#!/usr/bin/env bash
# The submerged soil layer against its targets (README.md), from the case's in-run probes
# at their last sample:
#   - column: the soil's sigma_yy at every probe point against -(rho_w g H_w + rho_s g d),
#     d = H_s - y (the base point y = 0.03 m included), within TOL %;
#   - water: the water's pressure against rho_w g (H_s + H_w - y), within TOL %, at the points
#     deeper than 2 dp below the free surface (as cases/soilColumn2D: a kernel cut by the
#     surface);
#   - interface: the soil's surface height at every position within dp/10 of H_s;
#   - mixing: no more than MIX % of either phase inside the other, at any sample.
# Prints the worst of each; exits 1 when a bound is exceeded.
# Usage: interfaceCheck.sh CASE TOL_PERCENT DP MIX_PERCENT [HS=0.4] [HW=0.4] [RHOS=2000]
set -euo pipefail
case=$1 tol=$2 dp=$3 mix=$4 Hs=${5:-0.4} Hw=${6:-0.4} rhos=${7:-2000}
dz=$(awk -v dp="$dp" 'BEGIN { print dp / 10 }')
pp=$case/postProcessing
for f in column/0/stress.dat water/0/p.dat interface/0/thickness.dat mixing/0/fraction.dat; do
  [ -s "$pp/$f" ] || { echo "interfaceCheck: no $pp/$f" >&2; exit 1; }
done
status=0
awk -v tol="$tol" -v Hs="$Hs" -v Hw="$Hw" -v rhos="$rhos" '
  /^# Probe/ { c = $NF; gsub(/[()]/, "", c); y[np++] = c }
  !/^#/ && NF > 1 { last = $0 }
  END {
    split(last, f, " "); g = 9.81; w = 0
    for (k = 0; k < np; k++) {
      ref = -(1000 * g * Hw + rhos * g * (Hs - y[k]))
      e = f[3 + 6 * k] / ref - 1; if (e < 0) e = -e
      if (e > w) { w = e; yw = y[k] }
    }
    printf "t = %s s: soil sigma_yy against rho_w g H_w + rho_s g d, worst %.2f %% (y = %s m)\n", f[1], 100 * w, yw
    exit (100 * w > tol)
  }' "$pp/column/0/stress.dat" || status=1
awk -v tol="$tol" -v Hs="$Hs" -v Hw="$Hw" -v dp="$dp" '
  /^# Probe/ { c = $NF; gsub(/[()]/, "", c); y[np++] = c }
  !/^#/ && NF > 1 { last = $0 }
  END {
    split(last, f, " "); w = 0
    for (k = 0; k < np; k++) {
      if (Hs + Hw - y[k] < 2 * dp) continue
      e = f[2 + k] / (1000 * 9.81 * (Hs + Hw - y[k])) - 1; if (e < 0) e = -e
      if (e > w) { w = e; yw = y[k] }
    }
    printf "water pressure against rho_w g d below 2 dp, worst %.2f %% (y = %s m)\n", 100 * w, yw
    exit (100 * w > tol)
  }' "$pp/water/0/p.dat" || status=1
awk -v dz="$dz" -v Hs="$Hs" '
  !/^#/ && NF > 1 { last = $0 }
  END {
    n = split(last, f, " "); w = 0
    for (k = 2; k <= n; k++) { e = f[k] - Hs; if (e < 0) e = -e; if (e > w) w = e }
    printf "interface height: largest departure from H_s %.2e m (bound %s)\n", w, dz
    exit (w > dz)
  }' "$pp/interface/0/thickness.dat" || status=1
awk -v mix="$mix" '
  !/^#/ && NF > 1 { if ($2 > a) a = $2; if ($3 > b) b = $3 }
  END {
    printf "interpenetration: at most %.2f %% of the water in the soil, %.2f %% of the soil in the water (bound %s %%)\n", 100 * a, 100 * b, mix
    exit (100 * a > mix || 100 * b > mix)
  }' "$pp/mixing/0/fraction.dat" || status=1
exit $status
