// The holes of tapered_holes_crossing (a cone frustum from the top, r 0.5 at its floor z 2 and
// 0.86 at the top, over a straight hole from the bottom, r 0.8, depth 1, outlines crossing seen
// along z) in a drafted block (ruled between 6 x 4 at z 0 and 5.6 x 3.6 at z 3): the block's
// sides taper at every height, so the slab maps between the two holes move the straight hole's
// imprint, by one affine map (the block's cross-section shrinking), which carries its outline up
// to the cone's floor before the crossing points are taken. Sweep z, many_to_many.
// Regenerate: gmsh tapered_holes_drafted_block.geo -2 -format msh41 -save_all -clscale 1 -o tapered_holes_drafted_block.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Point(1) = {0, 0, 0}; Point(2) = {6, 0, 0}; Point(3) = {6, 4, 0}; Point(4) = {0, 4, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Point(11) = {0.2, 0.2, 3}; Point(12) = {5.8, 0.2, 3}; Point(13) = {5.8, 3.8, 3}; Point(14) = {0.2, 3.8, 3};
Line(11) = {11, 12}; Line(12) = {12, 13}; Line(13) = {13, 14}; Line(14) = {14, 11};
Curve Loop(11) = {11, 12, 13, 14};
Ruled ThruSections(1) = {1, 11};
Cone(2) = {2.6, 2, 2, 0, 0, 1.1, 0.5, 0.9};
Cylinder(3) = {3.4, 2, -0.1, 0, 0, 1.1, 0.8};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
