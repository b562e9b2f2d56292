#!/usr/bin/env python3
"""junctionCheck.py STATE [TRAVEL]: the box's wall particles within dp/2 of a ramp (channel) particle
above the water in a written state (README.md, "The junction of the braked box and the ramp");
with TRAVEL (m) the box is first moved that far down the ramp, (1, -1)/sqrt 2: 0.98 m takes the
generated state (0/particles) to the braked box."""
import sys, math, struct
def read(path):
    data = open(path, 'rb').read()
    end = data.index(b'end_header\n') + len(b'end_header\n')
    hdr = data[:end].decode().splitlines()
    n = int([l for l in hdr if l.startswith('count')][0].split()[1])
    mats = [l for l in hdr if l.startswith('materials')][0].split()[2:]
    fields, off = {}, end
    for l in hdr:
        if not l.startswith('field'): continue
        _, name, typ, comp, _h = l.split()
        c, size = {'float64': ('d', 8), 'uint16': ('H', 2), 'uint8': ('B', 1), 'uint64': ('Q', 8)}[typ]
        k = n * int(comp)
        a = struct.unpack_from('<%d%s' % (k, c), data, off)
        off += k * size
        fields[name] = [a[i * int(comp):(i + 1) * int(comp)] for i in range(n)]
    return mats, fields
mats, f = read(sys.argv[1])
travel = float(sys.argv[2]) if len(sys.argv) > 2 else 0.0
r = math.sqrt(0.5)
mb, mc = mats.index('wall:box'), mats.index('wall:channel')
B = [(p[0] + travel * r, p[1] - travel * r) for p, m in zip(f['position'], f['material']) if m[0] == mb]
C = [p for p, m in zip(f['position'], f['material']) if m[0] == mc and p[0] < 0.0 and p[1] > 0.3]
i = next(i for i, m in enumerate(f['material']) if m[0] == mb)
dp = math.sqrt(f['mass'][i][0] / f['density'][i][0])
near, dmin = 0, 1e9
for b in B:
    d = min(math.hypot(b[0] - c[0], b[1] - c[1]) for c in C)
    dmin = min(dmin, d)
    near += d < 0.5 * dp
print(f"dp {dp:.4f}: {near} of {len(B)} box particles within dp/2 of a channel particle; "
      f"the closest box-channel pair {dmin / dp:.3f} dp")
