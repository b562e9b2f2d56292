# Writes an ASCII STL (stdout) of a closed block over [0,1]^2 whose top is a terrain,
# for tests/cases/meshInput.sh: awk -f terrainStl.awk > terrain.stl
function h(x, y) { return 0.5 + 0.1 * sin(6.2831853 * x) * cos(6.2831853 * y) }
function v(x, y, z) { printf "      vertex %.9g %.9g %.9g\n", x, y, z }
function tri(x1, y1, z1, x2, y2, z2, x3, y3, z3) {
  print "  facet normal 0 0 0"; print "    outer loop"
  v(x1, y1, z1); v(x2, y2, z2); v(x3, y3, z3)
  print "    endloop"; print "  endfacet"
}
BEGIN {
  n = 16; print "solid terrain"
  for (i = 0; i < n; i++) for (j = 0; j < n; j++) {
    x0 = i / n; x1 = (i + 1) / n; y0 = j / n; y1 = (j + 1) / n
    tri(x0, y0, h(x0, y0), x1, y0, h(x1, y0), x1, y1, h(x1, y1))
    tri(x0, y0, h(x0, y0), x1, y1, h(x1, y1), x0, y1, h(x0, y1))
    tri(x0, y0, 0, x1, y1, 0, x1, y0, 0)
    tri(x0, y0, 0, x0, y1, 0, x1, y1, 0)
  }
  for (k = 0; k < n; k++) {
    a = k / n; b = (k + 1) / n
    tri(a, 0, 0, b, 0, 0, b, 0, h(b, 0)); tri(a, 0, 0, b, 0, h(b, 0), a, 0, h(a, 0))
    tri(a, 1, 0, b, 1, h(b, 1), b, 1, 0); tri(a, 1, 0, a, 1, h(a, 1), b, 1, h(b, 1))
    tri(0, a, 0, 0, b, h(0, b), 0, b, 0); tri(0, a, 0, 0, a, h(0, a), 0, b, h(0, b))
    tri(1, a, 0, 1, b, 0, 1, b, h(1, b)); tri(1, a, 0, 1, b, h(1, b), 1, a, h(1, a))
  }
  print "endsolid terrain"
}
