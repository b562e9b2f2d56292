// The reference paper's Test 1a, back-to-back extrusion (README.md): a
// reservoir 40 m long, a soil block 10 m x 8 m and a water block 10 m x 8 m
// placed against each other at mid-tank. Physical groups: "soil", "water" (filled), "tank"
// (walls laid outside).
L = 40.0;
T = 20.0;  // the walls: 10 m in the paper, taller here for the run-up at the end walls
B = 10.0;  // block width
H = 8.0;   // block height
x0 = 0.5 * L - B;

Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, T, 0};
Point(4) = {0, T, 0};
Point(5) = {x0, 0, 0};
Point(6) = {x0 + B, 0, 0};
Point(7) = {x0 + 2 * B, 0, 0};
Point(8) = {x0 + 2 * B, H, 0};
Point(9) = {x0 + B, H, 0};
Point(10) = {x0, H, 0};

// The tank: floor and two side walls (open at the top).
Line(1) = {4, 1};
Line(2) = {1, 5};
Line(3) = {5, 6};
Line(4) = {6, 7};
Line(5) = {7, 2};
Line(6) = {2, 3};
// The blocks.
Line(7) = {7, 8};
Line(8) = {8, 9};
Line(9) = {9, 10};
Line(10) = {10, 5};
Line(11) = {6, 9}; // the face where they meet

Curve Loop(1) = {3, 11, 9, 10};
Plane Surface(1) = {1};
Curve Loop(2) = {4, 7, 8, -11};
Plane Surface(2) = {2};

Physical Surface("soil") = {1};
Physical Surface("water") = {2};
Physical Curve("tank") = {1, 2, 3, 4, 5, 6};
