// A U-shaped profile whose notch (1.42 deep) leaves a floor of 0.13 under it (6 x 1.55), extruded
// 4 along z: a one-to-one sweep with submapped U's as source and target. At the default size
// (diagonal / 20 = 0.369) the notch's walls and the profile's height round to the same count (4),
// which walks a lattice polygon whose notch bottom touches the floor; the interval assignment must
// keep them apart (the floor one interval thick).
//   gmsh u_deep_notch.geo -2 -format msh41 -save_all -o u_deep_notch.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
H = 1.55; D = 1.42;
Point(1) = {0, 0, 0}; Point(2) = {6, 0, 0}; Point(3) = {6, H, 0}; Point(4) = {4, H, 0};
Point(5) = {4, H - D, 0}; Point(6) = {2, H - D, 0}; Point(7) = {2, H, 0}; Point(8) = {0, H, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7, 8};
Plane Surface(1) = {1};
Extrude {0, 0, 4} { Surface{1}; }
