// Water at rest in a tank (README.md): H = 1 m of water in a tank
// 1 m wide and 1.2 m high. Physical groups: "water" (filled), "tank" (walls laid outside).
W = 1.0;
H = 1.0;
T = 1.2;

Point(1) = {0, 0, 0};
Point(2) = {W, 0, 0};
Point(3) = {W, H, 0};
Point(4) = {W, T, 0};
Point(5) = {0, T, 0};
Point(6) = {0, H, 0};

Line(1) = {1, 2}; // floor
Line(2) = {2, 3}; // right wall beside the water
Line(3) = {3, 4}; // right wall above it
Line(4) = {3, 6}; // free surface
Line(5) = {6, 1}; // left wall beside the water
Line(6) = {6, 5}; // left wall above it

Curve Loop(1) = {1, 2, 4, 5};
Plane Surface(1) = {1};

Physical Surface("water") = {1};
Physical Curve("tank") = {1, 2, 3, 5, 6};
