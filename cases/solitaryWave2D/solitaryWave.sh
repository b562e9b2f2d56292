#!/usr/bin/env bash
# The solitary wave's celerity and amplitude loss along the channel (README.md), from the
# in-run wave gauges (postProcessing/waves/0/eta.dat). At each gauge the crest is the largest
# elevation over the run, its time and height refined by the parabola through that sample and
# its two neighbours (samples every 0.005 s); the height is taken above the gauge's reading at
# t = 0 (the still surface as the gauge sees it). The crest's arrival time is the midpoint of
# the times the surface rises through and falls back through half that height (linear between
# samples): for the symmetric sech^2 profile that is the crest's time, and it does not wander
# along a flat crest as the time of the largest sample does (printed beside it). The crest
# celerity c is the least-squares slope of the gauges' x against those arrival times,
# compared with the first-order
# solitary wave's sqrt(g (h + a)) for a the mean crest height over the gauges (the wave the
# water carries) and, printed beside it, for the nominal a of the piston's table. The
# amplitude loss is 1 - a_last / a_first between the first and the last gauge. Exits 1 when
# |c / sqrt(g (h + a)) - 1| > CTOL % or the loss > LTOL % (the issue: 2 % and 5 % over 3 m).
# Usage: solitaryWave.sh CASE A_OVER_H [CTOL=2] [LTOL=5] [H=0.3]
set -euo pipefail
case=$1 r=$2 ctol=${3:-2} ltol=${4:-5} h=${5:-0.3}
eta=$case/postProcessing/waves/0/eta.dat
[ -s "$eta" ] || { echo "solitaryWave: no $eta" >&2; exit 1; }
awk -v r="$r" -v h="$h" -v ctol="$ctol" -v ltol="$ltol" '
  /^# Probe/ { p = $4; gsub(/[(]/, "", p); x[++ng] = p }
  !/^#/ && NF > 1 { nt++; t[nt] = $1; for (k = 2; k <= NF; k++) e[nt, k - 1] = $k }
  END {
    g = 9.81
    if (nt < 3 || !ng) { print "solitaryWave: too few samples"; exit 1 }
    for (k = 1; k <= ng; k++) {
      m = 0
      for (q = 1; q <= nt; q++) if (e[q, k] != "nan" && (!m || e[q, k] + 0 > e[m, k] + 0)) m = q
      if (!m || m == 1 || m == nt || e[1, k] == "nan" || e[m - 1, k] == "nan" || e[m + 1, k] == "nan") {
        printf "solitaryWave: no crest inside the run at x = %s m\n", x[k]; exit 1 }
      # The parabola through the samples m-1, m, m+1 (uneven times: the steps cut them).
      t0 = t[m - 1]; t1 = t[m]; t2 = t[m + 1]; y0 = e[m - 1, k]; y1 = e[m, k]; y2 = e[m + 1, k]
      d01 = (y1 - y0) / (t1 - t0); d12 = (y2 - y1) / (t2 - t1); c2 = (d12 - d01) / (t2 - t0)
      c1 = d01 - c2 * (t0 + t1)
      if (c2 < 0) { tc[k] = -c1 / (2 * c2); ac[k] = y1 + c1 * (tc[k] - t1) + c2 * (tc[k] ^ 2 - t1 ^ 2) }
      else { tc[k] = t1; ac[k] = y1 }
      ac[k] -= e[1, k]; base[k] = e[1, k]
      # The half-height crossings before and after the crest.
      half = e[1, k] + 0.5 * ac[k]; tu[k] = td[k] = ""
      for (q = m; q > 1 && tu[k] == ""; q--)
        if (e[q - 1, k] != "nan" && e[q - 1, k] < half) tu[k] = t[q - 1] + (half - e[q - 1, k]) / (e[q, k] - e[q - 1, k]) * (t[q] - t[q - 1])
      for (q = m; q < nt && td[k] == ""; q++)
        if (e[q + 1, k] != "nan" && e[q + 1, k] < half) td[k] = t[q] + (e[q, k] - half) / (e[q, k] - e[q + 1, k]) * (t[q + 1] - t[q])
      if (tu[k] == "" || td[k] == "") { printf "solitaryWave: the crest at x = %s m does not fall back to half its height inside the run\n", x[k]; exit 1 }
      tp[k] = tc[k]; tc[k] = 0.5 * (tu[k] + td[k])
    }
    sx = st = stt = sxt = 0; am = 0
    for (k = 1; k <= ng; k++) { sx += x[k]; st += tc[k]; stt += tc[k] ^ 2; sxt += x[k] * tc[k]; am += ac[k] }
    c = (ng * sxt - sx * st) / (ng * stt - st ^ 2); am /= ng
    # The fit'"'"'s rms residual in x, for its quality.
    b = (sx - c * st) / ng; res = 0
    for (k = 1; k <= ng; k++) res += (x[k] - b - c * tc[k]) ^ 2
    res = sqrt(res / ng)
    a0 = r * h; cs = sqrt(g * (h + am)); cn = sqrt(g * (h + a0))
    printf "solitary wave a/h = %g on h = %g m (nominal a = %.4f m, sqrt(g (h + a)) = %.4f m/s)\n", r, h, a0, cn
    printf "gauge x (m), crest arrival (s: half-height midpoint), time of the largest sample (s), crest height a (m), a / a_nominal, still reading at t = 0 (m):\n"
    for (k = 1; k <= ng; k++) printf "  %5.2f  %.4f  %.4f  %.5f  %.3f  %+.5f\n", x[k], tc[k], tp[k], ac[k], ac[k] / a0, base[k]
    spt = sptt = sxp = 0
    for (k = 1; k <= ng; k++) { spt += tp[k]; sptt += tp[k] ^ 2; sxp += x[k] * tp[k] }
    cp = (ng * sxp - sx * spt) / (ng * sptt - spt ^ 2)
    ce = 100 * (c / cs - 1); loss = 100 * (1 - ac[ng] / ac[1])
    printf "crest celerity (least squares over %d gauges, x = %.2f-%.2f m, rms residual %.4f m): %.4f m/s\n", ng, x[1], x[ng], res, c
    printf "  against sqrt(g (h + a)) with the mean crest height a = %.4f m (a/h %.3f): %.4f m/s: %+.2f %%\n", am, am / h, cs, ce
    printf "  against the nominal a = %.4f m: %.4f m/s: %+.2f %%\n", a0, cn, 100 * (c / cn - 1)
    printf "  (by the times of the largest samples instead: %.4f m/s, %+.2f %%)\n", cp, 100 * (cp / cs - 1)
    printf "amplitude: %.5f m at x = %.2f m, %.5f m at x = %.2f m: loss %.2f %% over %.2f m\n", ac[1], x[1], ac[ng], x[ng], loss, x[ng] - x[1]
    printf "summary: a/h %g c %.4f cerr %+.2f cerr_nominal %+.2f a_first %.5f a_last %.5f loss %.2f\n", r, c, ce, 100 * (c / cn - 1), ac[1], ac[ng], loss
    exit ((ce > ctol || ce < -ctol) || loss > ltol)
  }' "$eta"
