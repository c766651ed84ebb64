// Box 6 x 4 x 3 with two pockets from the top, [1.0, 2.97] x [1.0, 3.0] depth 1 and
// [3.0, 5.0] x [1.5, 2.5] depth 1.5, 0.03 apart: a thin rib between them.
// Sweep z, many_to_one: the facing sides get equal counts and the rib one row of quads.
// Regenerate: gmsh two_pockets_thin_rib.geo -2 -format msh41 -save_all -clscale 1 -o two_pockets_thin_rib.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Box(2) = {1.0, 1.0, 2, 1.97, 2.0, 1.1};
Box(3) = {3.0, 1.5, 1.5, 2.0, 1.0, 1.6};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
