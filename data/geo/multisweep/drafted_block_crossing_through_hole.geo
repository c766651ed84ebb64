// tapered_holes_drafted_block (a block drafted on every side; a cone frustum from the top, r 0.5 at
// its floor z 2 and 0.9 at the top, over a straight hole from the bottom, r 0.8, depth 1, outlines
// crossing seen along z) with a straight through hole as well (centre (1, 1), r 0.3): between the
// two crossing holes the block's sides move inward and the through hole's wall does not, a
// motion of the cross-section that no affine map gives, so the bottom hole's imprint reaches the
// cone's floor by the harmonic slab map alone, which is not known before meshing, and the cone's
// crossing columns cannot be placed. Sweep z, many_to_many; refused by the imprinting with the
// reason. (Two straight holes there are meshed: their outlines are projected straight along the
// sweep, and the slab maps move the imprints near the block's middle too little to matter.)
// Regenerate: gmsh drafted_block_crossing_through_hole.geo -2 -format msh41 -save_all -clscale 1 -o drafted_block_crossing_through_hole.msh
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
Cylinder(5) = {1, 1, -0.1, 0, 0, 3.2, 0.3};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3, 5}; Delete; };
