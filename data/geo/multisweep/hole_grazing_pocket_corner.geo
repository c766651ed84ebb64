// Box 6 x 4 x 3 with a square pocket from the top ([1.8,3.2] x [1.3,2.7], depth 1) and a blind hole
// from the bottom (centre (3.9, 1), r 0.7656, depth 1): seen along z the circle grazes the pocket's
// corner (3.2, 1.3), crossing its sides 0.01 and 0.004 from it; the faceted circle (default size)
// misses the corner by 0.0085. Sweep z, many_to_many: the hole's wall gets a column at the
// circle's point nearest the corner (internal::Wall_near_point), so the face of the arrangement
// between the two has a node across the gap from the corner; three pieces.
// Regenerate: gmsh hole_grazing_pocket_corner.geo -2 -format msh41 -save_all -clscale 1 -o hole_grazing_pocket_corner.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.8, 1.3, 2, 1.4, 1.4, 1.1};
Cylinder(3) = {3.9, 1.0, -0.1, 0, 0, 1.1, 0.7656};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
