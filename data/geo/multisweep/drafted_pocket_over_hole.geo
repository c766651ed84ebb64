// Box 6 x 4 x 3 with a drafted square pocket from the top (ruled between [1.6, 3.4] x [1.1, 2.9]
// at z 3 and [1.8, 3.2] x [1.3, 2.7] at its floor z 2: four planar walls 11 degrees off the sweep)
// over a straight blind hole from the bottom (centre (3.4, 2), r 0.6, depth 1): seen along z the
// circle crosses the floor's side x = 3.2. Sweep z, many_to_many.
// Regenerate: gmsh drafted_pocket_over_hole.geo -2 -format msh41 -save_all -clscale 1 -o drafted_pocket_over_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 3};
Point(101) = {1.8, 1.3, 2}; Point(102) = {3.2, 1.3, 2}; Point(103) = {3.2, 2.7, 2}; Point(104) = {1.8, 2.7, 2};
Line(101) = {101, 102}; Line(102) = {102, 103}; Line(103) = {103, 104}; Line(104) = {104, 101};
Curve Loop(101) = {101, 102, 103, 104};
Point(111) = {1.58, 1.08, 3.1}; Point(112) = {3.42, 1.08, 3.1}; Point(113) = {3.42, 2.92, 3.1}; Point(114) = {1.58, 2.92, 3.1};
Line(111) = {111, 112}; Line(112) = {112, 113}; Line(113) = {113, 114}; Line(114) = {114, 111};
Curve Loop(111) = {111, 112, 113, 114};
Ruled ThruSections(2) = {101, 111};
Cylinder(3) = {3.4, 2, -0.1, 0, 0, 1.1, 0.6};
BooleanDifference(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
