// Bui et al. (2008) aluminium-bar collapse (README.md): a column 0.2 m
// long and 0.1 m high against a wall at x = 0, on a bed reaching to x = 1.2 m.
// Physical groups: "soil" (filled), "wall" (the left wall), "bed" (the floor).
L = 0.2;
H = 0.1;
B = 1.2;   // bed length: a thin sheet of particles runs far ahead of the deposit
T = 0.15;  // wall height

Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, H, 0};
Point(4) = {0, H, 0};
Point(5) = {B, 0, 0};
Point(6) = {0, T, 0};

Line(1) = {1, 2}; // bed under the column
Line(2) = {2, 3}; // free face (removed gate)
Line(3) = {3, 4}; // top
Line(4) = {4, 1}; // wall beside the column
Line(5) = {2, 5}; // bed beyond the column
Line(6) = {4, 6}; // wall above the column

Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Physical Surface("soil") = {1};
Physical Curve("wall") = {4, 6};
Physical Curve("bed") = {1, 5};
