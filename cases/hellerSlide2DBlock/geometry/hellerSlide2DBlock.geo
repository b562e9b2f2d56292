// The reference paper's Test 2 after Heller (2007) (cases/hellerSlide2D/README.md): a 45 degree
// ramp into a channel with still water h = 0.300 m deep; a granular slide 0.600 m long and
// 0.118 m thick on the ramp, its centroid 1.285 m up the ramp from the shoreline (where the
// slide box opened). x runs along the channel from the shoreline (0, h), y is up.
// Physical groups: "slide", "water" (filled), "channel" (the ramp and the channel floor),
// "end" (the far wall).
h = 0.300;      // still water depth
L = 4.505;      // channel length from the shoreline (between lattice columns)
R = 2.000;      // ramp length above the shoreline
ls = 0.600;     // slide length along the ramp
s = 0.118;      // slide thickness
c = 1.285;      // the slide's centroid, up the ramp from the shoreline
top = 0.8;      // the far wall's height
r = Sqrt(0.5);  // cos 45 = sin 45

// Ramp and channel: the ramp x + y = h from its top down to its toe (h, 0).
Point(1) = {-R * r, h + R * r, 0};
Point(2) = {0, h, 0};            // the shoreline
Point(3) = {h, 0, 0};            // the toe
Point(4) = {L, 0, 0};
Point(5) = {L, h, 0};
Point(6) = {L, top, 0};

// The slide: a rectangle on the ramp; along the ramp up u = (-r, r), normal n = (r, r).
a = c - 0.5 * ls;  // its front, up the ramp from the shoreline
b = c + 0.5 * ls;  // its back
Point(11) = {-a * r, h + a * r, 0};
Point(12) = {-b * r, h + b * r, 0};
Point(13) = {-b * r + s * r, h + b * r + s * r, 0};
Point(14) = {-a * r + s * r, h + a * r + s * r, 0};

Line(1) = {1, 12};   // ramp above the slide
Line(2) = {12, 11};  // ramp under the slide
Line(3) = {11, 2};   // ramp between the slide and the shoreline
Line(4) = {2, 3};    // ramp under the water
Line(5) = {3, 4};    // channel floor
Line(6) = {4, 5};    // far wall beside the water
Line(7) = {5, 6};    // far wall above it
Line(8) = {5, 2};    // still water surface
Line(9) = {12, 13};  // slide back
Line(10) = {13, 14}; // slide top
Line(11) = {14, 11}; // slide front

Curve Loop(1) = {4, 5, 6, 8};
Plane Surface(1) = {1};
Curve Loop(2) = {2, -11, -10, -9};
Plane Surface(2) = {2};

Physical Surface("water") = {1};
Physical Surface("slide") = {2};
Physical Curve("channel") = {1, 2, 3, 4, 5};
Physical Curve("end") = {6, 7};
