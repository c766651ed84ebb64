// A hexagonal prism (circumradius 2, height 1.5) with a through bore (r 0.8) and a counterbore
// from the top (r 1.2, floor at z 1).
// Sweep z, many_to_one: {top, counterbore floor} -> the bottom. The counterbore's wall runs from
// one source (the top) down to the other (its floor): its count must equal the difference of the
// two caps' levels, which the walls along the hexagon's sides and the bore fix on their own.
// Regenerate: gmsh counterbored_hex_nut.geo -2 -format msh41 -save_all -clscale 1 -o counterbored_hex_nut.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Point(1) = {2, 0, 0}; Point(2) = {1, 1.7320508, 0}; Point(3) = {-1, 1.7320508, 0};
Point(4) = {-2, 0, 0}; Point(5) = {-1, -1.7320508, 0}; Point(6) = {1, -1.7320508, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};
Curve Loop(1) = {1:6};
Plane Surface(1) = {1};
Extrude {0, 0, 1.5} { Surface{1}; }
Cylinder(10) = {0, 0, -0.1, 0, 0, 1.7, 0.8};
Cylinder(11) = {0, 0, 1.0, 0, 0, 0.6, 1.2};
BooleanDifference(12) = { Volume{1}; Delete; }{ Volume{10, 11}; Delete; };
