// A small 3D dam break: a water block 0.4 m long, 0.4 m wide and 0.6 m high at the end of
// a tank 1.6 m x 0.4 m, 0.8 m high, open at the top. The walls are drawn as a volume, a
// shell t = 0.12 m thick (3 layers at dp = 0.04 m, more than the kernel support 2.4 dp).
// Physical groups: "water" and "tank" (both volumes, filled on one lattice).
SetFactory("OpenCASCADE");
t = 0.12;
Box(1) = {-t, -t, -t, 1.6 + 2 * t, 0.4 + 2 * t, 0.8 + t}; // tank and walls
Box(2) = {0, 0, 0, 1.6, 0.4, 0.8 + t};                    // the tank's inside (open top)
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Box(4) = {0, 0, 0, 0.4, 0.4, 0.6};                        // the water
Physical Volume("tank") = {3};
Physical Volume("water") = {4};
