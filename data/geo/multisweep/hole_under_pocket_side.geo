// Box 6 x 4 x 3 with a pocket from the top ([1.5,4.5] x [1,3], depth 1) and a blind hole from the
// bottom (centre (3,1.2), r 0.7, depth 1): seen along z the circle crosses one side of the pocket
// twice (one mapped wall cut at two points). Sweep z, many_to_many; four pieces.
// Regenerate: gmsh hole_under_pocket_side.geo -2 -format msh41 -save_all -clscale 1 -o hole_under_pocket_side.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.5, 1.0, 2, 3.0, 2.0, 1.1};
Cylinder(3) = {3.0, 1.2, -0.1, 0, 0, 1.1, 0.7};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
