// A 1.0 m x 0.6 m tank with a water column (0.3 m x 0.4 m) on the left and a soil wedge
// (0.4 m long, 0.3 m high) against the right wall. Only the Physical groups matter to
// sphGenerate: water, soil (surfaces filled with particles) and tank (curves along which
// wall layers are laid, outside the fluid).
Point(1) = {0.0, 0.0, 0};
Point(2) = {0.3, 0.0, 0};
Point(3) = {0.6, 0.0, 0};
Point(4) = {1.0, 0.0, 0};
Point(5) = {1.0, 0.3, 0};
Point(6) = {1.0, 0.6, 0};
Point(7) = {0.3, 0.4, 0};
Point(8) = {0.0, 0.4, 0};
Point(9) = {0.0, 0.6, 0};

Line(1) = {1, 2};  // floor under the water
Line(2) = {2, 3};  // bare floor
Line(3) = {3, 4};  // floor under the soil
Line(4) = {4, 5};  // right wall beside the soil
Line(5) = {5, 6};  // right wall above it
Line(6) = {2, 7};  // water column: right side
Line(7) = {7, 8};  //               top
Line(8) = {8, 1};  // left wall beside the water
Line(9) = {8, 9};  // left wall above it
Line(10) = {3, 5}; // soil slope

Curve Loop(1) = {1, 6, 7, 8};
Plane Surface(1) = {1};
Curve Loop(2) = {3, 4, -10};
Plane Surface(2) = {2};

Physical Surface("water") = {1};
Physical Surface("soil") = {2};
Physical Curve("tank") = {1, 2, 3, 4, 5, 8, 9};
