// A saturated gravel layer under still water (README.md): H_s = 0.1 m of porous gravel under
// H_w = 0.2 m of water in a tank 0.2 m wide and 0.4 m high. Physical groups: "gravel",
// "water" (filled), "tank" (walls laid outside).
W = 0.2;
Hs = 0.1;
Hw = 0.2;
T = 0.4;

Point(1) = {0, 0, 0};
Point(2) = {W, 0, 0};
Point(3) = {W, Hs, 0};
Point(4) = {0, Hs, 0};
Point(5) = {W, Hs + Hw, 0};
Point(6) = {0, Hs + Hw, 0};
Point(7) = {W, T, 0};
Point(8) = {0, T, 0};

Line(1) = {1, 2};  // floor
Line(2) = {2, 3};  // right wall beside the gravel
Line(3) = {3, 4};  // the gravel's surface
Line(4) = {4, 1};  // left wall beside the gravel
Line(5) = {3, 5};  // right wall beside the water
Line(6) = {5, 6};  // free surface
Line(7) = {6, 4};  // left wall beside the water
Line(8) = {5, 7};  // right wall above
Line(9) = {6, 8};  // left wall above

Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Curve Loop(2) = {-3, 5, 6, 7};
Plane Surface(2) = {2};

Physical Surface("gravel") = {1};
Physical Surface("water") = {2};
Physical Curve("tank") = {1, 2, 4, 5, 7, 8, 9};
