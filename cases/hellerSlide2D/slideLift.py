#!/usr/bin/env python3
"""slideLift.py RUN...: the slide's centroid velocity normal to the 45 degree ramp, (Ux + Uy)/sqrt 2,
after the release, its largest over 0.56-0.78 s, and its distance from the ramp, (x + y - 0.3)/sqrt 2,
from RUN/postProcessing/slide/*/centroid.dat (README.md, "The junction of the braked box and
the ramp")."""
import sys, glob, math
r = math.sqrt(0.5)
times = [0.60, 0.62, 0.64, 0.66, 0.68, 0.70, 0.72, 0.74, 0.76]
for run in sys.argv[1:]:
    rows = []
    for f in sorted(glob.glob(run + '/postProcessing/slide/*/centroid.dat')):
        for l in open(f):
            if l.startswith('#'): continue
            t, c, x, y, v, ux, uy, L = map(float, l.split())
            rows.append((t, (ux + uy) * r, (x + y - 0.3) * r))
    pick = lambda t0: min(rows, key=lambda a: abs(a[0] - t0))
    vn = ' / '.join('%+.3f' % pick(t)[1] for t in times)
    peak = max((a for a in rows if 0.56 <= a[0] <= 0.78), key=lambda a: a[1])
    print(f"{run}: v_n at {'/'.join('%.2f' % t for t in times)} s: {vn} m/s; "
          f"peak {peak[1]:+.3f} at {peak[0]:.3f} s; distance from the ramp at 0.60 / 0.76 s "
          f"{pick(0.60)[2]:.4f} / {pick(0.76)[2]:.4f} m")
