#!/usr/bin/env bash
# The wave against Heller & Hager (2010) (VALIDATION.md hellerSlide2D), from the in-run probes:
# the slide's impact speed V_s (its front's speed where the front crosses the shoreline, s = 0
# of the `slide` probe) and thickness s (the largest thickness at the shoreline, LDS0) give
#   F = V_s / sqrt(g h), S = s / h, M = rho_s V / (rho_w h^2), P = F S^1/2 M^1/4 cos(6 alpha/7)^1/2,
#   a_M / h = 4/9 P^4/5, x_M / h = 11/2 P^1/2, a(x) / h = 3/5 (P (x/h)^-1/3)^4/5 (x >= x_M),
# V the slide's bulk area (2D: volume per unit width); the simulated a_M is the largest surface
# elevation over every gauge and sample, x_M its gauge. Prints both and the decay; exits 1 when
# the simulated a_M is off the equation's by more than TOL % (Heller & Hager's own scatter is
# about +-30 %).
# Usage: hellerWave.sh CASE [TOL_PERCENT=30] [H=0.3] [V=0.0708] [RHOS=1720] [ALPHA=45]
set -euo pipefail
case=$1 tol=${2:-30} h=${3:-0.3} V=${4:-0.0708} rhos=${5:-1720} alpha=${6:-45}
pp=$case/postProcessing
for f in slide/0/front.dat slide/0/thickness.dat waves/0/eta.dat; do
  [ -s "$pp/$f" ] || { echo "hellerWave: no $pp/$f" >&2; exit 1; }
done
read -r vs ti < <(awk '!/^#/ && NF > 1 { if (!done && $2 >= 0 && seen) {
    w = -p / ($2 - p); printf "%.4f %.4f\n", pv + w * ($3 - pv), pt + w * ($1 - pt); done = 1 }
    seen = 1; p = $2; pv = $3; pt = $1 }
  END { if (!done) print "nan nan" }' "$pp/slide/0/front.dat")
s=$(awk '!/^#/ && NF > 1 { if ($3 > m) m = $3 } END { printf "%.4f", m }' "$pp/slide/0/thickness.dat")
awk -v vs="$vs" -v ti="$ti" -v s="$s" -v h="$h" -v V="$V" -v rhos="$rhos" -v alpha="$alpha" -v tol="$tol" '
  /^# Probe/ { c = $4; gsub(/[(]/, "", c); x[++ng] = c }
  !/^#/ && NF > 1 {
    nt++; t[nt] = $1
    for (k = 2; k <= NF; k++) {
      eta[nt, k - 1] = $k
      if ($k != "nan" && $k > a[k - 1]) { a[k - 1] = $k; ta[k - 1] = $1 }
    }
  }
  END {
    if (vs == "nan") { print "hellerWave: the slide front never reached the shoreline"; exit 1 }
    g = 9.81; pi = atan2(0, -1)
    F = vs / sqrt(g * h); S = s / h; M = rhos * V / (1000 * h * h)
    P = F * sqrt(S) * M ^ 0.25 * sqrt(cos(6 * alpha / 7 * pi / 180))
    aM = h * 4 / 9 * P ^ 0.8; xM = h * 5.5 * sqrt(P)
    best = 0
    for (k = 1; k <= ng; k++) if (a[k] > best) { best = a[k]; kb = k }
    printf "impact: t = %.3f s, V_s = %.3f m/s (front speed at the shoreline), s = %.4f m (largest thickness there)\n", ti, vs, s
    printf "F = %.3f, S = %.3f, M = %.3f, P = %.3f (validity: F 0.86-6.83, S 0.09-1.64, M 0.11-10.02, P 0.17-8.13)\n", F, S, M, P
    printf "Heller & Hager: a_M = %.4f m at x_M = %.3f m; simulated: a_M = %.4f m at x = %.2f m (t = %.3f s): %+.1f %%\n", aM, xM, best, x[kb], ta[kb], 100 * (best / aM - 1)
    printf "gauge x (m), largest elevation (m), at t (s), the decay equation for x >= x_M (m):\n"
    for (k = 1; k <= ng; k++) {
      if (x[k] >= xM) printf "  %5.2f  %.4f  %.3f  %.4f\n", x[k], a[k], ta[k], h * 0.6 * (P * (x[k] / h) ^ (-1 / 3)) ^ 0.8
      else printf "  %5.2f  %.4f  %.3f\n", x[k], a[k], ta[k]
    }
    # The leading wave between the gauges nearest x_M and 1 m beyond: its celerity, from the
    # times its front first lifts each gauge to half its largest elevation there (the time
    # of the largest elevation itself wanders along a flat crest), against a solitary wave
    # of that amplitude, c = sqrt(g (h + a)).
    for (k = 1; k <= ng; k++) { if (!k1 && x[k] >= xM) k1 = k; if (!k2 && x[k] >= xM + 1) k2 = k }
    for (q = 1; q <= nt; q++) {
      if (!t1 && eta[q, k1] != "nan" && eta[q, k1] >= 0.5 * a[k1]) t1 = t[q]
      if (!t2 && eta[q, k2] != "nan" && eta[q, k2] >= 0.5 * a[k2]) t2 = t[q]
    }
    if (k1 && k2 && t2 > t1) {
      c = (x[k2] - x[k1]) / (t2 - t1); am = 0.5 * (a[k1] + a[k2]); cs = sqrt(g * (h + am))
      printf "crest celerity x = %.2f-%.2f m: %.3f m/s, sqrt(g (h + a)) = %.3f m/s: %+.1f %%\n", x[k1], x[k2], c, cs, 100 * (c / cs - 1)
    }
    e = best / aM - 1; if (e < 0) e = -e
    exit (100 * e > tol)
  }' "$pp/waves/0/eta.dat"
