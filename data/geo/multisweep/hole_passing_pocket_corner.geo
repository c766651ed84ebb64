// Box 6 x 4 x 3 with a square pocket from the top ([1.8, 3.2] x [1.3, 2.7], depth 1) and a blind
// hole from the bottom (centre (3.9, 0.9), r 0.74, depth 1): seen along z the circle passes by the
// pocket's corner (3.2, 1.3) 0.066 outside it (a sixth of an interval), without crossing. Sweep z,
// many_to_many: a column of the hole's wall is put at the circle's point nearest the corner.
// Regenerate: gmsh hole_passing_pocket_corner.geo -2 -format msh41 -save_all -clscale 1 -o hole_passing_pocket_corner.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.8, 1.3, 2, 1.4, 1.4, 1.1};
Cylinder(3) = {3.9, 0.9, -0.1, 0, 0, 1.1, 0.74};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
