// A 2D wave channel of Heller's depth (h = 0.300 m, cases/hellerSlide2D) with a piston
// wavemaker at its left end ("piston", a prescribed-motion wall: constant/pistonMotion.dat)
// and a fixed wall at its right end, L = 5.5 m from the piston's rest position: the gauges
// run from 1 to 4 m, and the far wall's reflection returns to the last gauge about 1.5 s after
// the crest has passed it. x runs along the channel from the piston at rest, y is up.
h = 0.300;    // still water depth
L = 5.500;    // the far wall
top = 0.8;    // the walls' height: above the crest of a/h 0.6 (0.48 m) and its run-up
Point(1) = {0, 0, 0};
Point(2) = {L, 0, 0};
Point(3) = {L, h, 0};
Point(4) = {0, h, 0};
Point(5) = {L, top, 0};
Point(6) = {0, top, 0};

Line(1) = {1, 2}; // channel floor
Line(2) = {2, 3}; // far wall beside the water
Line(3) = {3, 4}; // still water surface
Line(4) = {4, 1}; // piston face beside the water
Line(5) = {3, 5}; // far wall above the water
Line(6) = {6, 4}; // piston face above the water

Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Physical Surface("water") = {1};
Physical Curve("channel") = {1};
Physical Curve("end") = {2, 5};
Physical Curve("piston") = {4, 6};
