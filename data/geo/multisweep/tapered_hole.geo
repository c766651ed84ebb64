// A block [0,4]x[0,3]x[0,2] with a strongly tapered blind hole from the top (a cone frustum, centre
// (1.8,1.5), r 0.5 at its floor z 0.6, r 0.9 at the top, 0.9 from the block's wall there).
// Sweep z, many_to_one. Meshed validly; min scaled Jacobian 0.24 with the arrangement in the frame of
// the top layer (0.047 in the frame of the floor): see doc/multisweep.md.
// Regenerate: gmsh tapered_hole.geo -2 -format msh41 -save_all -clscale 1 -o tapered_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 4, 3, 2};
Cone(2) = {1.8, 1.5, 0.6, 0, 0, 1.4, 0.5, 0.9};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
