// countersink_cap_crossing_hole: box 6 x 4 x 3 with a counterbored-and-countersunk hole from the
// top (a bore r 0.5 from z 2.2 to 2.7 under a 45-degree countersink, r 0.5 to 0.8 at the top face)
// and a blind hole from the bottom (centre (3.3, 2.3), r 0.7, depth 1.2). The countersink is as
// steep across the sweep as along it, so it is a cap (a target facing up), not a linking surface;
// seen along z the bottom hole's circle crosses the bore's (a wall: columns at the crossing points)
// and also the countersink's outer rim, an edge between two caps where no wall stands and no
// column is put. Sweep z, many_to_many; refused by the imprinting ("imprints cross away from the
// columns ...": the crossing would need new curve nodes on the rim).
// Regenerate: gmsh countersink_cap_crossing_hole.geo -2 -format msh41 -save_all -clscale 1 -o countersink_cap_crossing_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Cylinder(2) = {2.4, 2, 2.2, 0, 0, 0.9, 0.5};
Cone(3) = {2.4, 2, 2.7, 0, 0, 0.4, 0.5, 0.9};
Cylinder(4) = {3.3, 2.3, -0.1, 0, 0, 1.3, 0.7};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
