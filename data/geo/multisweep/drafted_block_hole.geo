// A block drafted on every side (ruled between 6 x 4 at z 0 and 5.6 x 3.6 at z 3) with one straight
// blind hole from the bottom (centre (3.4, 2), r 0.8, depth 1): many_to_one, no crossing; the
// baseline of drafted_block_holes_crossing and tapered_holes_drafted_block.
// Regenerate: gmsh drafted_block_hole.geo -2 -format msh41 -save_all -clscale 1 -o drafted_block_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Point(1) = {0, 0, 0}; Point(2) = {6, 0, 0}; Point(3) = {6, 4, 0}; Point(4) = {0, 4, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Point(11) = {0.2, 0.2, 3}; Point(12) = {5.8, 0.2, 3}; Point(13) = {5.8, 3.8, 3}; Point(14) = {0.2, 3.8, 3};
Line(11) = {11, 12}; Line(12) = {12, 13}; Line(13) = {13, 14}; Line(14) = {14, 11};
Curve Loop(11) = {11, 12, 13, 14};
Ruled ThruSections(1) = {1, 11};
Cylinder(3) = {3.4, 2, -0.1, 0, 0, 1.1, 0.8};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{3}; Delete; };
