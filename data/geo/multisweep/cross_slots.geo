// Box 6 x 6 x 3 with a slot from the top along x ([0.8,5.2] x [2.3,3.7], depth 1) and one from the
// bottom along y ([2.4,3.6] x [0.8,5.2], depth 1): seen along z the outlines cross at four points
// (mapped walls on both sides), and the face outside both is bounded by a cross whose arms' ends
// have their reflex corners an odd number of intervals apart at the default size (0.45): the
// all-quad split gives those corners two quads each. Sweep z, many_to_many; six pieces.
// Regenerate: gmsh cross_slots.geo -2 -format msh41 -save_all -clscale 1 -o cross_slots.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 6, 3};
Box(2) = {0.8, 2.3, 2, 4.4, 1.4, 1.1};
Box(3) = {2.4, 0.8, -0.1, 1.2, 4.4, 1.1};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
