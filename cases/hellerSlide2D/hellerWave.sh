#!/usr/bin/env bash
# The wave against Heller & Hager (2010) (README.md), from the in-run probes.
# Heller's impact speed V_s is the slide centroid's velocity when the centroid crosses the
# shoreline, and s the slide's thickness there: the `slide` probe's impact.dat (its centroid's
# speed along the ramp, interpolated between samples, and the largest thickness at the
# shoreline, LDS0). They give
#   F = V_s / sqrt(g h), S = s / h, M = rho_s V / (rho_w h^2), P = F S^1/2 M^1/4 cos(6 alpha/7)^1/2,
#   a_M / h = 4/9 P^4/5, x_M / h = 11/2 P^1/2, a(x) / h = 3/5 (P (x/h)^-1/3)^4/5 (x >= x_M),
# V the slide's bulk area (2D: volume per unit width). The simulated a_M is the largest surface
# elevation over the samples of the gauges of the propagation zone: beyond the slide's
# run-out, the largest x its body front (the particle with 2 % of the slide's mass ahead of
# it, front.dat bodyX) reaches. Nearer the shoreline the gauges stand over the slide, which
# heaps the water as it runs under it; that near-field heap is printed apart, not compared
# (Heller & Hager's a_M is the wave's). Prints a(x) against the decay equation at every
# gauge from x_M on, and the leading wave's celerity; exits 1 when the simulated a_M is off
# the equation's by more than TOL % (Heller & Hager's own scatter is about +-30 %). The
# foremost particle's speed where it crosses the shoreline is printed for comparison: a
# tongue of a few particles that runs ahead of the body, faster as dp shrinks.
# Usage: hellerWave.sh CASE [TOL_PERCENT=30] [H=0.3] [V=0.0708] [RHOS=1720] [ALPHA=45]
set -euo pipefail
case=$1 tol=${2:-30} h=${3:-0.3} V=${4:-0.0708} rhos=${5:-1720} alpha=${6:-45}
pp=$case/postProcessing
. "$(dirname "$0")/probeSeries.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
series slide impact.dat > "$work/impact.dat"
series slide front.dat > "$work/front.dat"
series waves eta.dat > "$work/eta.dat"
for f in impact front eta; do
  grep -q -v '^#' "$work/$f.dat" || { echo "hellerWave: no samples in $pp/*/*/$f.dat" >&2; exit 1; }
done
# impact.dat: Time velocity thickness length (one row a run; a run resumed after the impact
# writes nan: the first row with a number).
read -r ti vs s len < <(awk '!/^#/ && NF > 1 && $2 != "nan" { print $1, $2, $3, $4; f = 1; exit }
  END { if (!f) print "nan nan nan nan" }' "$work/impact.dat")
# front.dat: Time front frontVelocity x y bodyFront bodyX bodyY.
read -r vf tf xrun < <(awk '!/^#/ && NF > 1 {
    if (!done && $2 >= 0 && seen) { w = -p / ($2 - p); vf = pv + w * ($3 - pv); tf = pt + w * ($1 - pt); done = 1 }
    seen = 1; p = $2; pv = $3; pt = $1
    if ($7 != "nan" && (!run || $7 > xrun)) { xrun = $7; run = 1 } }
  END { printf "%s %s %s\n", done ? sprintf("%.4f", vf) : "nan", done ? sprintf("%.4f", tf) : "nan", run ? xrun : "nan" }' \
  "$work/front.dat")
mkdir -p "$pp/hellerWave"
decay=$pp/hellerWave/decay.dat
awk -v decay="$decay" -v vs="$vs" -v ti="$ti" -v s="$s" -v len="$len" -v vf="$vf" -v tf="$tf" -v xrun="$xrun" \
  -v h="$h" -v V="$V" -v rhos="$rhos" -v alpha="$alpha" -v tol="$tol" '
  /^# Probe/ { c = $4; gsub(/[(]/, "", c); x[++ng] = c }
  !/^#/ && NF > 1 {
    nt++; t[nt] = $1
    for (k = 2; k <= NF; k++) {
      eta[nt, k - 1] = $k
      if ($k != "nan" && (!((k - 1) in a) || $k > a[k - 1])) { a[k - 1] = $k; ta[k - 1] = $1 }
    }
  }
  END {
    if (vs == "nan") { print "hellerWave: the slide centroid never crossed the shoreline"; exit 1 }
    if (xrun == "nan") { print "hellerWave: no body front in front.dat"; exit 1 }
    g = 9.81; pi = atan2(0, -1)
    F = vs / sqrt(g * h); S = s / h; M = rhos * V / (1000 * h * h)
    P = F * sqrt(S) * M ^ 0.25 * sqrt(cos(6 * alpha / 7 * pi / 180))
    aM = h * 4 / 9 * P ^ 0.8; xM = h * 5.5 * sqrt(P)
    printf "impact: t = %.3f s, V_s = %.3f m/s (the centroid'"'"'s speed along the ramp where it crosses the shoreline), s = %.4f m (largest thickness there), slide length %.3f m\n", ti, vs, s, len
    printf "  (the foremost particle crosses at t = %.3f s at %.3f m/s: a tongue, not the body)\n", tf, vf
    printf "F = %.3f, S = %.3f, M = %.3f, P = %.3f (validity: F 0.86-6.83, S 0.09-1.64, M 0.11-10.02, P 0.17-8.13)\n", F, S, M, P
    # The propagation zone: the gauges beyond the run-out of the slide body.
    for (k = 1; k <= ng; k++) if (!kp && x[k] > xrun) kp = k
    if (!kp) { printf "hellerWave: no gauge beyond the slide body'"'"'s run-out x = %.3f m\n", xrun; exit 1 }
    heap = 0; kh = 0
    for (k = 1; k < kp; k++) if ((k in a) && (!kh || a[k] > heap)) { heap = a[k]; kh = k }
    best = 0; kb = 0
    for (k = kp; k <= ng; k++) if ((k in a) && (!kb || a[k] > best)) { best = a[k]; kb = k }
    if (!kb) { print "hellerWave: every gauge of the propagation zone is dry"; exit 1 }
    printf "propagation zone: gauges from x = %.2f m (beyond the slide body'"'"'s run-out, x = %.3f m)\n", x[kp], xrun
    if (kh) printf "near field (x < %.2f m, over the slide): largest elevation %.4f m at x = %.2f m (t = %.3f s), not compared\n", x[kp], heap, x[kh], ta[kh]
    printf "Heller & Hager: a_M = %.4f m at x_M = %.3f m; simulated (propagation zone): a_M = %.4f m at x = %.2f m (t = %.3f s): %+.1f %%\n", aM, xM, best, x[kb], ta[kb], 100 * (best / aM - 1)
    printf "gauge x (m), largest elevation (m), at t (s); from x_M on the decay equation a(x) (m) and the simulated against it:\n"
    for (k = 1; k <= ng; k++) {
      zone = k < kp ? "near field" : ""
      if (!(k in a)) { printf "  %5.2f  dry\n", x[k]; continue }
      ax = h * 0.6 * (P * (x[k] / h) ^ (-1 / 3)) ^ 0.8
      if (x[k] >= xM)
        printf "  %5.2f  %.4f  %.3f  %.4f  %+6.1f %%  %s\n", x[k], a[k], ta[k], ax, 100 * (a[k] / ax - 1), zone
      else printf "  %5.2f  %.4f  %.3f  %s\n", x[k], a[k], ta[k], zone
      printf "%g %.4f %.3f %s %s\n", x[k], a[k], ta[k], (x[k] >= xM ? sprintf("%.4f", ax) : "nan"), (k < kp ? 1 : 0) > decay
    }
    printf "# x_M %.4f a_M %.4f propagation_from %.2f P %.4f\n", xM, aM, x[kp], P > decay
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
    # One line for scripts (hellerSweep.sh): the impact, the propagation zone against the
    # equations, and a(x) at the gauges at 2, 3 and 4 m (simulated/equation).
    line = sprintf("summary: V_s %.3f s %.4f P %.3f aM_eq %.4f xM_eq %.3f aM %.4f x %.2f heap %.4f", vs, s, P, aM, xM, best, x[kb], heap)
    for (k = 1; k <= ng; k++)
      if ((x[k] == 2 || x[k] == 3 || x[k] == 4) && (k in a) && x[k] >= xM)
        line = line sprintf(" a(%g) %.4f/%.4f", x[k], a[k], h * 0.6 * (P * (x[k] / h) ^ (-1 / 3)) ^ 0.8)
    print line
    e = best / aM - 1; if (e < 0) e = -e
    exit (100 * e > tol)
  }' "$work/eta.dat" || status=$?
# The figure: the largest elevation at each gauge against the decay equation, a_M and x_M.
if [ -s "$decay" ] && command -v "${SPH_GNUPLOT:-gnuplot}" > /dev/null; then
  read -r _ _ xM _ aM _ xp _ P < <(grep '^# x_M' "$decay")
  cat > "$pp/hellerWave/decay.gp" <<GP
set terminal pngcairo size 800,500 noenhanced
set output 'decay.png'
set xlabel 'x, distance from the shoreline (m)'
set ylabel 'largest surface elevation (m)'
set key bottom left
set grid
set arrow from $xp, graph 0 to $xp, graph 1 nohead dt 2 lc rgb 'gray'
set label 'propagation zone' at $xp, graph 0.95 offset 1,0
a(x) = $h * 0.6 * ($P * (x / $h)**(-1./3))**0.8
plot 'decay.dat' using 1:(\$5 == 1 ? \$2 : 1/0) with points pt 6 ps 1.5 lc rgb '#888888' title 'near-field heap (over the slide)', \
     'decay.dat' using 1:(\$5 == 0 ? \$2 : 1/0) with linespoints pt 7 lc rgb '#1f77b4' title 'simulated', \
     [x = $xM:*] a(x) with lines lw 2 lc rgb '#d62728' title 'Heller & Hager (2010) decay a(x)', \
     '+' using ($xM):($aM) with points pt 5 ps 1.5 lc rgb '#d62728' title 'Heller & Hager a_M at x_M'
GP
  (cd "$pp/hellerWave" && "${SPH_GNUPLOT:-gnuplot}" decay.gp 2> /dev/null) && echo "figure: $pp/hellerWave/decay.png"
fi
exit "${status:-0}"
