// A block [0,4]x[0,3]x[0,2] with a drafted blind hole from the top (a cone frustum, centre (2,1.5),
// r 0.6 at its floor z 0.6, r 0.85 at the top: 10 degrees of draft).
// Sweep z, many_to_one: {block top, hole floor} -> block bottom (or the reverse).
// Regenerate: gmsh drafted_hole.geo -2 -format msh41 -save_all -clscale 1 -o drafted_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 4, 3, 2};
Cone(2) = {2, 1.5, 0.6, 0, 0, 1.4, 0.6, 0.85};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
