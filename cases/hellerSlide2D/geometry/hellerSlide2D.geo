// The reference paper's Test 2 after Heller (2007) with Heller's slide box (the paper, section
// 3.2): a 45 degree ramp into a 2D channel with still water h = 0.300 m deep; a granular slide
// 0.600 m long and 0.118 m thick at rest in a box whose centroid is 2.200 m up the ramp from
// the shoreline. The box (its floor and back plate, group "box") and its front flap ("flap")
// are prescribed-motion walls: they accelerate down the ramp until the centroid is 1.285 m up
// the ramp at V_box = 3.25 m/s, where the flap lifts out of the way and the box brakes. The
// fixed ramp ("channel") starts where the braked box's floor ends. x runs along the channel
// from the shoreline (0, h), y is up.
h = 0.300;      // still water depth
L = 4.505;      // channel length from the shoreline (between lattice columns)
ls = 0.600;     // slide length along the ramp
s = 0.118;      // slide thickness
c = 2.200;      // the slide's centroid at rest, up the ramp from the shoreline
e = 0.920;      // the fixed ramp's upper end: the braked box's floor front (constant/boxMotion.dat)
top = 0.8;      // the far wall's height
r = Sqrt(0.5);  // cos 45 = sin 45

// Along the ramp up u = (-r, r), normal n = (r, r); q up the ramp from the shoreline.
a = c - 0.5 * ls;  // the slide's front
b = c + 0.5 * ls;  // its back
Point(1) = {-e * r, h + e * r, 0};   // the fixed ramp's upper end
Point(2) = {0, h, 0};                // the shoreline
Point(3) = {h, 0, 0};                // the toe
Point(4) = {L, 0, 0};
Point(5) = {L, h, 0};
Point(6) = {L, top, 0};
Point(11) = {-a * r, h + a * r, 0};
Point(12) = {-b * r, h + b * r, 0};
Point(13) = {-b * r + s * r, h + b * r + s * r, 0};
Point(14) = {-a * r + s * r, h + a * r + s * r, 0};

Line(1) = {1, 2};    // the fixed ramp above the water
Line(2) = {2, 3};    // the ramp under the water
Line(3) = {3, 4};    // channel floor
Line(4) = {4, 5};    // far wall beside the water
Line(5) = {5, 6};    // far wall above it
Line(6) = {5, 2};    // still water surface
Line(7) = {12, 11};  // the box's floor under the slide
Line(8) = {12, 13};  // slide back, against the box's back plate
Line(10) = {13, 14}; // slide top
Line(11) = {14, 11}; // slide front, against the flap

Curve Loop(1) = {2, 3, 4, 6};
Plane Surface(1) = {1};
Curve Loop(2) = {7, -11, -10, -8};
Plane Surface(2) = {2};

Physical Surface("water") = {1};
Physical Surface("slide") = {2};
Physical Curve("channel") = {1, 2, 3};
Physical Curve("end") = {4, 5};
Physical Curve("box") = {7, 8};
Physical Curve("flap") = {11};
