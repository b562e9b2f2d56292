// Dry soil column at rest in 3D (the 3D twin of cases/soilColumn2D): H = 1 m of soil on a
// 1 m x 1 m footprint in a box 1.2 m high. The walls are drawn as a volume, a shell
// t = 0.3 m thick (3 layers at dp = 0.1 m, more than the kernel support 2.4 dp), open at the
// top. Physical groups: "soil" and "box" (both volumes, filled on one lattice).
SetFactory("OpenCASCADE");
W = 3.0;
H = 1.0;
T = 1.2;
t = 0.3;
Box(1) = {-t, -t, -t, W + 2 * t, W + 2 * t, T + t}; // box and walls
Box(2) = {0, 0, 0, W, W, T + t};                    // the box's inside (open top)
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Box(4) = {0, 0, 0, W, W, H};                        // the soil
Physical Volume("box") = {3};
Physical Volume("soil") = {4};
