#!/usr/bin/env bash
# The soil column's stress against the geostatic state (README.md), from the
# in-run `column` points probe: at the last sample, every probe point deeper than 2 dp below
# the surface y = H (z = H in 3D) must have
#   |sigma_yy / (-rho g d) - 1| <= TOL %   and   |(sigma_xx / sigma_yy) / K0 - 1| <= TOL %,
# d = H - y, K0 = nu / (1 - nu) (in 3D sigma_zz is the vertical stress, d = H - z); and no drift: |U| <= UMAX m/s at every point and sample of the
# last half of the run. Prints the worst errors; exits 1 when a bound is exceeded.
# Usage: stressError.sh CASE TOL_PERCENT DP [UMAX=5e-3] [H=1] [RHO=2100] [NU=0.3]
set -euo pipefail
case=$1 tol=$2 dp=$3 umax=${4:-5e-3} H=${5:-1} rho=${6:-2100} nu=${7:-0.3}
dir=$case/postProcessing/column/0
[ -s "$dir/stress.dat" ] && [ -s "$dir/U.dat" ] || { echo "stressError: no $dir/{stress,U}.dat" >&2; exit 1; }
awk -v tol="$tol" -v dp="$dp" -v H="$H" -v rho="$rho" -v nu="$nu" '
  /^# Probe/ { c = $NF; gsub(/[()]/, "", c); y[$3] = c; dim = NF - 3; np++ }
  !/^#/ && NF > 1 { last = $0 }
  END {
    n = split(last, f, " "); K0 = nu / (1 - nu); g = 9.81; wv = 0; wk = 0; used = 0
    for (k = 0; k < np; k++) {
      d = H - y[k]
      if (d < 2 * dp) continue
      sxx = f[2 + 6 * k]; syy = f[(dim == 3 ? 4 : 3) + 6 * k] # XX YY ZZ XY YZ XZ
      ev = syy / (-rho * g * d) - 1; ek = (sxx / syy) / K0 - 1
      if (ev < 0) ev = -ev
      if (ek < 0) ek = -ek
      if (ev > wv) { wv = ev; dv = d }
      if (ek > wk) { wk = ek; dk = d }
      used++
    }
    printf "t = %s s, %d points below 2 dp: worst sigma_yy error %.2f %% (d = %.2f m), worst sigma_xx/sigma_yy vs K0 %.2f %% (d = %.2f m)\n", f[1], used, 100 * wv, dv, 100 * wk, dk
    exit (used == 0 || 100 * wv > tol || 100 * wk > tol)
  }' "$dir/stress.dat"
awk -v umax="$umax" '
  /^# Probe/ { dim = NF - 3 }
  !/^#/ && NF > 1 { t[++n] = $1; row[n] = $0 }
  END {
    w = 0
    for (i = 1; i <= n; i++) {
      if (t[i] < t[n] / 2) continue
      m = split(row[i], f, " ")
      for (k = 2; k < m; k += dim) {
        s = f[k] * f[k] + f[k + 1] * f[k + 1] + (dim == 3 ? f[k + 2] * f[k + 2] : 0)
        if (s > w * w) w = sqrt(s)
      }
    }
    printf "largest |U| over the last half of the run: %.2e m/s (bound %s)\n", w, umax
    exit (w > umax)
  }' "$dir/U.dat"
