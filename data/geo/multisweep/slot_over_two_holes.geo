// Block 8 x 4 x 3 with a slot from the top ([1,7] x [1.4,2.4], depth 0.8) over two blind holes from
// the bottom (r 0.6, depth 1.2, centres (2.5, 2.2) and (5.5, 1.6)): each circle crosses one long
// side of the slot twice. Sweep z, many_to_many; six pieces.
// Regenerate: gmsh slot_over_two_holes.geo -2 -format msh41 -save_all -clscale 1 -o slot_over_two_holes.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 8, 4, 3};
Box(2) = {1.0, 1.4, 2.2, 6.0, 1.0, 0.9};
Cylinder(3) = {2.5, 2.2, -0.1, 0, 0, 1.3, 0.6};
Cylinder(4) = {5.5, 1.6, -0.1, 0, 0, 1.3, 0.6};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
