#!/usr/bin/env bash
# The slide's centroid velocity normal to the 45 degree ramp, (Ux + Uy)/sqrt 2, after the
# release, its largest over 0.56-0.78 s, and its distance from the ramp, (x + y - 0.3)/sqrt 2,
# from RUN/postProcessing/slide/*/centroid.dat (README.md, "The junction of the braked box and
# the ramp").
# Usage: bash slideLift.sh RUN...
[ $# -gt 0 ] || { echo "usage: bash slideLift.sh RUN..." >&2; exit 1; }
for run in "$@"; do
  files=$(ls "$run"/postProcessing/slide/*/centroid.dat 2>/dev/null | sort -t/ -k3 -g)
  [ -n "$files" ] || { echo "slideLift.sh: no $run/postProcessing/slide/*/centroid.dat" >&2; exit 1; }
  cat $files | awk -v run="$run" '
    BEGIN { r = sqrt(0.5); nt = split("0.60 0.62 0.64 0.66 0.68 0.70 0.72 0.74 0.76", T, " ") }
    /^#/ { next }
    { n++; t[n] = $1; vn[n] = ($6 + $7) * r; dist[n] = ($3 + $4 - 0.3) * r
      if ($1 >= 0.56 && $1 <= 0.78 && (peak == "" || vn[n] > peak)) { peak = vn[n]; tp = $1 } }
    function at(t0,   k, best, d) { best = 1; for (k = 1; k <= n; k++) { d = t[k] - t0; if (d < 0) d = -d
                                      if (d < bd || k == 1) { bd = d; best = k } } return best }
    END {
      line = ""; times = ""
      for (k = 1; k <= nt; k++) { line = line (k > 1 ? " / " : "") sprintf("%+.3f", vn[at(T[k])])
                                  times = times (k > 1 ? "/" : "") T[k] }
      printf "%s: v_n at %s s: %s m/s; peak %+.3f at %.3f s; distance from the ramp at 0.60 / 0.76 s %.4f / %.4f m\n",
             run, times, line, peak, tp, dist[at(0.60)], dist[at(0.76)]
    }'
done
