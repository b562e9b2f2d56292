// Dry soil column at rest (README.md): H = 1 m of soil in a box 3 m wide
// and 1.2 m high, so that the centre line x = 1.5 m is clear of what the side walls do to the
// top layers (README.md). Physical groups: "soil" (filled), "box" (walls laid outside).
W = 3.0;
H = 1.0;
T = 1.2;

Point(1) = {0, 0, 0};
Point(2) = {W, 0, 0};
Point(3) = {W, H, 0};
Point(4) = {W, T, 0};
Point(5) = {0, T, 0};
Point(6) = {0, H, 0};

Line(1) = {1, 2}; // floor
Line(2) = {2, 3}; // right wall beside the soil
Line(3) = {3, 4}; // right wall above it
Line(4) = {3, 6}; // free surface
Line(5) = {6, 1}; // left wall beside the soil
Line(6) = {6, 5}; // left wall above it

Curve Loop(1) = {1, 2, 4, 5};
Plane Surface(1) = {1};

Physical Surface("soil") = {1};
Physical Curve("box") = {1, 2, 3, 5, 6};
