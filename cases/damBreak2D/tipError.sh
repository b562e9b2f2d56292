#!/usr/bin/env bash
# The dam-tip error in metres, as DualSPHysics' 2D dam-break validation reports it: the front
# on the line y = 0.03 m (the case's `tip` probe: phase fraction 1/2, as MeasureTool's density
# 500 on a line of points) against the Koshizuka & Oka series shipped with DualSPHysics
# (reference/DualSPHysics-damTip-KoshizukaOka1996.csv, a = 1 m), both interpolated at
# t = 0.01 k s inside the series' range (0.092 to 0.751 s): the mean of |x_sim - x_exp|.
# Prints it beside DualSPHysics 5.4's own figure on the anchor configuration (dp 0.01 m,
# Wendland, h = sqrt 2 dp, alpha 0.02, delta 0.1, Verlet, CFL 0.2): 0.220 m. Exits 1 when
# the error exceeds BOUND_M (default: no bound).
# Usage: tipError.sh [CASE_DIR] [BOUND_M] [PROBE]
case=${1:-$(dirname "$0")}
bound=${2:-}
probe=${3:-tip}
series=$(ls -1 "$case"/postProcessing/"$probe"/*/front.dat 2>/dev/null | sort -V)
[ -n "$series" ] || { echo "tipError: no postProcessing/$probe/*/front.dat in $case" >&2; exit 2; }
ref=$(dirname "$0")/reference/DualSPHysics-damTip-KoshizukaOka1996.csv
awk -v bound="$bound" '
  function at(t, X, Y, n,   k) {
    for (k = 1; k < n; k++) if (X[k] <= t && t <= X[k + 1])
      return Y[k] + (Y[k + 1] - Y[k]) * (t - X[k]) / (X[k + 1] - X[k])
    return ""
  }
  FNR == 1 { file++ }
  file == 1 { if (/^#/ || /^time/) next; split($0, f, ","); T[++n] = f[1] + 0; X[n] = f[2] + 0; next }
  /^#/ || $2 == "nan" { next }
  { ns++; S[ns] = $1 + 0; F[ns] = $2 + 0 }
  END {
    for (k = 0; 0.01 * k <= T[n]; k++) {
      t = 0.01 * k
      if (t < T[1] || ns < 2 || t < S[1] || t > S[ns]) continue
      e = at(t, S, F, ns) - at(t, T, X, n); sum += (e > 0 ? e : -e); m++
    }
    if (m == 0) { print "tipError: no sample inside the reference range"; exit 2 }
    printf "dam-tip mean absolute error against Koshizuka & Oka (DualSPHysics series): %.3f m over %d samples (DualSPHysics 5.4 on the anchor configuration: 0.220 m)\n", sum / m, m
    if (bound != "") printf "criterion: dam-tip error at most %.3f m: %s\n", bound, sum / m <= bound + 0 ? "met" : "NOT met"
    exit (bound != "" && sum / m > bound + 0 ? 1 : 0)
  }' "$ref" $series
