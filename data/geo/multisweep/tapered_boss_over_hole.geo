// Plate 6 x 4 x 1 with a tapered boss on top (a cone frustum, centre (3, 2), r 1 at the plate,
// 0.7 at its top z 2) and a blind hole from the bottom (centre (3.9, 2), r 0.4, depth 0.5): seen
// along z the hole's circle crosses the boss's foot. Sweep z, many_to_many: the crossing points are
// taken on the boss wall's lower loop.
// Regenerate: gmsh tapered_boss_over_hole.geo -2 -format msh41 -save_all -clscale 1 -o tapered_boss_over_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 1};
Cone(2) = {3, 2, 1, 0, 0, 1, 1, 0.7};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {3.9, 2, -0.1, 0, 0, 0.6, 0.4};
BooleanDifference(5) = { Volume{3}; Delete; }{ Volume{4}; Delete; };
