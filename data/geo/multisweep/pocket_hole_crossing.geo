// Box 6 x 4 x 3 with a square pocket from the top ([1.8,3.2] x [1.3,2.7], depth 1) and a blind hole
// from the bottom (centre (3.4,2), r 0.8, depth 1): seen along z the circle crosses two sides of the
// pocket. Sweep z, many_to_many: the pocket's walls are mapped, their sides across the sweep are cut
// at the crossing points (see doc/multisweep.md step 3); four pieces. The crossing on the side at
// y = 1.3 is 0.16 from the pocket's corner (3.2, 1.3), hence the short interval there.
// Regenerate: gmsh pocket_hole_crossing.geo -2 -format msh41 -save_all -clscale 1 -o pocket_hole_crossing.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.8, 1.3, 2, 1.4, 1.4, 1.1};
Cylinder(3) = {3.4, 2, -0.1, 0, 0, 1.1, 0.8};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
