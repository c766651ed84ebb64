// steep_drafted_block_cone_through_hole: a block drafted steeply on every side (6 x 4 at the
// bottom, 4.8 x 2.8 at the top, height 3) with a cone frustum from the top (r 0.5 at its floor z 2,
// 0.8 at the top), a straight hole from the bottom (centre (3.4, 2), r 0.8, to z 1), outlines
// crossing seen along z, and a straight through hole (r 0.3 at (1.2, 1.2)): between the two
// crossing walls the block's sides move inward by 0.2 and the through hole does not, a motion no
// affine map gives; the bottom hole's ceiling loop is carried up to the cone's floor by the
// harmonic map of the cross-sections. Sweep z, many_to_many.
// Regenerate: gmsh steep_drafted_block_cone_through_hole.geo -2 -format msh41 -save_all -clscale 1 -o steep_drafted_block_cone_through_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Point(1) = {0, 0, 0}; Point(2) = {6, 0, 0}; Point(3) = {6, 4, 0}; Point(4) = {0, 4, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Point(11) = {0.6, 0.6, 3}; Point(12) = {5.4, 0.6, 3}; Point(13) = {5.4, 3.4, 3}; Point(14) = {0.6, 3.4, 3};
Line(11) = {11, 12}; Line(12) = {12, 13}; Line(13) = {13, 14}; Line(14) = {14, 11};
Curve Loop(11) = {11, 12, 13, 14};
Ruled ThruSections(1) = {1, 11};
Cone(2) = {2.6, 2, 2, 0, 0, 1.1, 0.5, 0.8};
Cylinder(3) = {3.4, 2, -0.1, 0, 0, 1.1, 0.8};
Cylinder(5) = {1.2, 1.2, -0.1, 0, 0, 3.2, 0.3};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3, 5}; Delete; };
