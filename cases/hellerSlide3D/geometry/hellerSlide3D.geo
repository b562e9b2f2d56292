// The reference paper's Test 2 after Heller (2007) in Heller's 3D channel: the 2D case's
// profile (cases/hellerSlide2D/geometry/hellerSlide2D.geo, with its slide box) drawn in the
// x-z plane and swept across the channel, W = 0.500 m wide between two side walls, the slide
// ws = 0.472 m wide in its middle. x runs along the channel from the shoreline (0, y, h), y
// across it (the centre plane y = 0), z up. The box's floor and back plate (group "box") and
// its front flap ("flap") span the channel's width; the fixed ramp ("channel") starts where
// the braked box's floor ends. The side walls ("sides") cover the channel to z = top and the
// ramp to d normal to it, above the box's start. The walls are surfaces: sphGenerate lays
// their wall layers outside the fluid (share/docs/sphGenerate.md, "Wall layers").
h = 0.300;      // still water depth
L = 4.50 + 1 / 60; // channel length from the shoreline: halfway between the lattice columns
                // of dp 1/30 m ((i + 1) dp with latticeOrigin x = dp/2), dp/3 from those of
                // the test's dp 0.05 m
ls = 0.600;     // slide length along the ramp
s = 0.118;      // slide thickness
c = 2.200;      // the slide's centroid at rest, up the ramp from the shoreline
e = 0.920;      // the fixed ramp's upper end: the braked box's floor front (constant/boxMotion.dat)
top = 0.75;     // the far wall's and the side walls' height
W = 0.500;      // channel width
ws = 0.472;     // slide width
d = 0.35;       // the side walls' height normal to the ramp (the flap lifts 0.36 m: it may
                // leave them, it moves within the channel's width)
sb = 2.55;      // the side walls' upper end up the ramp (the box's back plate at 2.5 m)
r = Sqrt(0.5);  // cos 45 = sin 45

// Along the ramp up u = (-r, 0, r), normal n = (r, 0, r); q up the ramp from the shoreline.
a = c - 0.5 * ls;  // the slide's front
b = c + 0.5 * ls;  // its back
y0 = -0.5 * W;

// The water and the channel's floor, ramp and far wall, drawn at y = -W/2, swept by W.
Point(1) = {-e * r, y0, h + e * r};   // the fixed ramp's upper end
Point(2) = {0, y0, h};                // the shoreline
Point(3) = {h, y0, 0};                // the toe
Point(4) = {L, y0, 0};
Point(5) = {L, y0, h};
Point(6) = {L, y0, top};
Line(1) = {1, 2};    // the fixed ramp above the water
Line(2) = {2, 3};    // the ramp under the water
Line(3) = {3, 4};    // channel floor
Line(4) = {4, 5};    // far wall beside the water
Line(5) = {5, 6};    // far wall above it
Line(6) = {5, 2};    // still water surface
Curve Loop(1) = {2, 3, 4, 6};
Plane Surface(1) = {1};

// The slide at rest in the box, at y = -ws/2, swept by ws.
Point(11) = {-a * r, -0.5 * ws, h + a * r};
Point(12) = {-b * r, -0.5 * ws, h + b * r};
Point(13) = {-b * r + s * r, -0.5 * ws, h + b * r + s * r};
Point(14) = {-a * r + s * r, -0.5 * ws, h + a * r + s * r};
Line(11) = {12, 11};
Line(12) = {11, 14};
Line(13) = {14, 13};
Line(14) = {13, 12};
Curve Loop(2) = {11, 12, 13, 14};
Plane Surface(2) = {2};

// The box's floor and back plate and its flap, at y = -W/2, swept by W.
Point(21) = {-a * r, y0, h + a * r};
Point(22) = {-b * r, y0, h + b * r};
Point(23) = {-b * r + s * r, y0, h + b * r + s * r};
Point(24) = {-a * r + s * r, y0, h + a * r + s * r};
Line(21) = {22, 21}; // the box's floor under the slide
Line(22) = {22, 23}; // its back plate
Line(23) = {24, 21}; // the flap, at the slide's front

// The side walls: the profile under the ramp from sb down to the toe, along the floor, up the
// far wall to top, back along z = top to the line d normal above the ramp, up along it.
xq = -(top - h) + 2 * d * r; // where z = top meets the line d above the ramp
For k In {0 : 1}
  yk = y0 + k * W;
  p = newp;
  Point(p) = {-sb * r, yk, h + sb * r};
  Point(p + 1) = {h, yk, 0};
  Point(p + 2) = {L, yk, 0};
  Point(p + 3) = {L, yk, top};
  Point(p + 4) = {xq, yk, top};
  Point(p + 5) = {-sb * r + d * r, yk, h + sb * r + d * r};
  q = newl;
  For j In {0 : 5}
    Line(q + j) = {p + j, p + (j + 1) % 6};
  EndFor
  cl = newll;
  Curve Loop(cl) = {q : q + 5};
  side[k] = news;
  Plane Surface(side[k]) = {cl};
EndFor

// The sweeps across the channel (after every drawn entity: they number their own).
water[] = Extrude {0, W, 0} { Surface{1}; };  // top, volume, then the sides of curves 2, 3, 4, 6
rampAbove[] = Extrude {0, W, 0} { Curve{1}; };
endAbove[] = Extrude {0, W, 0} { Curve{5}; };
slide[] = Extrude {0, ws, 0} { Surface{2}; };
boxFloor[] = Extrude {0, W, 0} { Curve{21}; };
boxBack[] = Extrude {0, W, 0} { Curve{22}; };
flap[] = Extrude {0, W, 0} { Curve{23}; };

Physical Volume("water") = {water[1]};
Physical Volume("slide") = {slide[1]};
Physical Surface("channel") = {rampAbove[1], water[2], water[3]};
Physical Surface("end") = {water[4], endAbove[1]};
Physical Surface("sides") = {side[0], side[1]};
Physical Surface("box") = {boxFloor[1], boxBack[1]};
Physical Surface("flap") = {flap[1]};
