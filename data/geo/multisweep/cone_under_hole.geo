// Box 6 x 4 x 3 with a straight blind hole from the top (centre (2.6, 2), r 0.6, floor z 1.8) and
// a tapered one from the bottom (centre (3.5, 2), r 0.9 at the bottom, 0.5 at its floor z 1.2):
// seen along z the hole's circle crosses the cone's floor. Sweep z, many_to_many.
// Regenerate: gmsh cone_under_hole.geo -2 -format msh41 -save_all -clscale 1 -o cone_under_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cylinder(2) = {2.6, 2, 1.8, 0, 0, 1.3, 0.6};
Cone(3) = {3.5, 2, -0.1, 0, 0, 1.3, 0.93, 0.5};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
