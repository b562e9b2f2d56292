// The reference paper's Test 1b, face-to-face impact (README.md): the blocks of
// Test 1a (cases/backToBack2D), a soil block 10 m x 8 m and a water block 10 m x 8 m, at the two
// ends of a reservoir 40 m long, collapsing towards each other. Physical groups: "soil",
// "water" (filled), "tank" (walls laid outside).
L = 40.0;
T = 20.0;  // the walls: 10 m in the paper, taller here for the run-up where the two meet
B = 10.0;  // block width
H = 8.0;   // block height

Point(1) = {0, 0, 0};
Point(2) = {B, 0, 0};
Point(3) = {L - B, 0, 0};
Point(4) = {L, 0, 0};
Point(5) = {L, H, 0};
Point(6) = {L, T, 0};
Point(7) = {L - B, H, 0};
Point(8) = {B, H, 0};
Point(9) = {0, H, 0};
Point(10) = {0, T, 0};

Line(1) = {1, 2};   // floor under the soil
Line(2) = {2, 3};   // floor between the blocks
Line(3) = {3, 4};   // floor under the water
Line(4) = {4, 5};   // right wall beside the water
Line(5) = {5, 6};   // right wall above it
Line(6) = {5, 7};   // water top
Line(7) = {7, 3};   // water face
Line(8) = {2, 8};   // soil face
Line(9) = {8, 9};   // soil top
Line(10) = {9, 1};  // left wall beside the soil
Line(11) = {9, 10}; // left wall above it

Curve Loop(1) = {1, 8, 9, 10};
Plane Surface(1) = {1};
Curve Loop(2) = {3, 4, 6, 7};
Plane Surface(2) = {2};

Physical Surface("soil") = {1};
Physical Surface("water") = {2};
Physical Curve("tank") = {1, 2, 3, 4, 5, 10, 11};
