// drafted_block_cone_under_hole_two_through_holes: cone_under_hole's walls (a straight hole from
// the top, r 0.6 from z 1.8, over a cone frustum from the bottom, r 0.93 at z -0.1 to 0.5 at its
// ceiling z 1.2, outlines crossing seen along z) in a block drafted on every side (6 x 4 at the
// bottom, 5.6 x 3.6 at the top, height 3) with two straight through holes (r 0.3 at (1, 1), r
// 0.35 at (5, 3)): between the two crossing walls the block's sides move inward and the through
// holes do not, a motion no affine map gives; the cone's ceiling loop is carried up to the top
// hole's floor by the harmonic map of the cross-sections. Sweep z, many_to_many.
// Regenerate: gmsh drafted_block_cone_under_hole_two_through_holes.geo -2 -format msh41 -save_all -clscale 1 -o drafted_block_cone_under_hole_two_through_holes.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Point(1) = {0, 0, 0}; Point(2) = {6, 0, 0}; Point(3) = {6, 4, 0}; Point(4) = {0, 4, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Point(11) = {0.2, 0.2, 3}; Point(12) = {5.8, 0.2, 3}; Point(13) = {5.8, 3.8, 3}; Point(14) = {0.2, 3.8, 3};
Line(11) = {11, 12}; Line(12) = {12, 13}; Line(13) = {13, 14}; Line(14) = {14, 11};
Curve Loop(11) = {11, 12, 13, 14};
Ruled ThruSections(1) = {1, 11};
Cylinder(2) = {2.6, 2, 1.8, 0, 0, 1.3, 0.6};
Cone(3) = {3.5, 2, -0.1, 0, 0, 1.3, 0.93, 0.5};
Cylinder(5) = {1, 1, -0.1, 0, 0, 3.2, 0.3};
Cylinder(6) = {5, 3, -0.1, 0, 0, 3.2, 0.35};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3, 5, 6}; Delete; };
