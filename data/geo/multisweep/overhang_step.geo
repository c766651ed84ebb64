// A drafted plate, wider at the top: [0,4]x[0,3] at z 0, [-0.3,4.3]x[-0.3,3.3] at z 1 (walls leaning
// out by 17 degrees), with a block [-0.1,1.3]x[0.6,2.4]x[1,2] standing on it near its edge: the
// block's footprint overhangs the plate's bottom, so projected along the sweep the block's outline
// crosses the plate's lower outline; mapped layer by layer through the plate's cage it does not.
// Sweep z, many_to_one: {block top, plate top} -> plate bottom (or the reverse).
// Regenerate: gmsh overhang_step.geo -2 -format msh41 -save_all -clscale 1 -o overhang_step.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Point(1) = {0, 0, 0}; Point(2) = {4, 0, 0}; Point(3) = {4, 3, 0}; Point(4) = {0, 3, 0};
Point(5) = {-0.3, -0.3, 1}; Point(6) = {4.3, -0.3, 1}; Point(7) = {4.3, 3.3, 1}; Point(8) = {-0.3, 3.3, 1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8};
ThruSections(1) = {1, 2};
Box(2) = {-0.1, 0.6, 1, 1.4, 1.8, 1};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
