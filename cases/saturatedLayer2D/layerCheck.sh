#!/usr/bin/env bash
# The saturated layer against its targets (README.md), from the in-run probes at their last
# sample:
#   - grains: sigma'_yy at each `column` point against Terzaghi's -(rho_s - (1 - n) rho_w) g d,
#     d = H_s - y, within STRESS %;
#   - pore water: the pressure at each `pores` point against rho_w g (H - y), within PORE %;
#   - surface: the gravel's surface height within dp/2 of H_s (no grain lifted or sunk).
# Prints the worst of each; exits 1 when a bound is exceeded.
# Usage: layerCheck.sh CASE STRESS_PERCENT PORE_PERCENT DP [HS=0.1] [H=0.3]
set -euo pipefail
case=$1 stress=$2 pore=$3 dp=$4 Hs=${5:-0.1} H=${6:-0.3}
pp=$case/postProcessing
for f in column/0/stress.dat pores/0/p.dat surface/0/thickness.dat; do
  [ -s "$pp/$f" ] || { echo "layerCheck: no $pp/$f" >&2; exit 1; }
done
status=0
awk -v tol="$stress" -v Hs="$Hs" '
  /^# Probe/ { c = $NF; gsub(/[()]/, "", c); y[np++] = c }
  !/^#/ && NF > 1 { last = $0 }
  END {
    split(last, f, " "); w = 0
    for (k = 0; k < np; k++) {
      ref = -(1600 - 0.6 * 1000) * 9.81 * (Hs - y[k])
      e = f[3 + 6 * k] / ref - 1; if (e < 0) e = -e
      if (e > w) { w = e; yw = y[k] }
    }
    printf "t = %s s: sigma'\''_yy against Terzaghi (rho_s - (1 - n) rho_w) g d, worst %.2f %% (y = %s m)\n", f[1], 100 * w, yw
    exit (100 * w > tol)
  }' "$pp/column/0/stress.dat" || status=1
awk -v tol="$pore" -v H="$H" '
  /^# Probe/ { c = $NF; gsub(/[()]/, "", c); y[np++] = c }
  !/^#/ && NF > 1 { last = $0 }
  END {
    split(last, f, " "); w = 0
    for (k = 0; k < np; k++) {
      e = f[2 + k] / (1000 * 9.81 * (H - y[k])) - 1; if (e < 0) e = -e
      if (e > w) { w = e; yw = y[k] }
    }
    printf "pore pressure against rho_w g (H - y), worst %.2f %% (y = %s m)\n", 100 * w, yw
    exit (100 * w > tol)
  }' "$pp/pores/0/p.dat" || status=1
awk -v dp="$dp" -v Hs="$Hs" '
  !/^#/ && NF > 1 { last = $0 }
  END {
    n = split(last, f, " "); w = 0
    for (k = 2; k <= n; k++) { e = f[k] - Hs; if (e < 0) e = -e; if (e > w) w = e }
    printf "surface height: largest departure from H_s %.2e m (bound dp/2 = %s m)\n", w, dp / 2
    exit (w > dp / 2)
  }' "$pp/surface/0/thickness.dat" || status=1
exit $status
