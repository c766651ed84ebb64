// A stepped part on three levels whose walls all have draft: a 5 x 4 plate (walls leaning in by 8.5
// degrees), a 2.8 x 2.6 step on it (the same draft) and a round boss with 10 degrees of draft (a cone
// frustum, r 0.7 to 0.55) on the step.
// Sweep z, many_to_one: {boss top, step top, plate top} -> plate bottom (or the reverse).
// Regenerate: gmsh drafted_steps.geo -2 -format msh41 -save_all -clscale 1 -o drafted_steps.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
// level 1: 5 x 4 at z = 0, walls leaning in by 0.15 over its height 1
Point(1) = {0, 0, 0}; Point(2) = {5, 0, 0}; Point(3) = {5, 4, 0}; Point(4) = {0, 4, 0};
Point(5) = {0.15, 0.15, 1}; Point(6) = {4.85, 0.15, 1}; Point(7) = {4.85, 3.85, 1}; Point(8) = {0.15, 3.85, 1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8};
ThruSections(1) = {1, 2};
// level 2: 2.8 x 2.6 at z = 1, walls leaning in by 0.15 over its height 1
Point(101) = {0.6, 0.7, 1}; Point(102) = {3.4, 0.7, 1}; Point(103) = {3.4, 3.3, 1}; Point(104) = {0.6, 3.3, 1};
Point(105) = {0.75, 0.85, 2}; Point(106) = {3.25, 0.85, 2}; Point(107) = {3.25, 3.15, 2}; Point(108) = {0.75, 3.15, 2};
Line(101) = {101, 102}; Line(102) = {102, 103}; Line(103) = {103, 104}; Line(104) = {104, 101};
Line(105) = {105, 106}; Line(106) = {106, 107}; Line(107) = {107, 108}; Line(108) = {108, 105};
Curve Loop(101) = {101, 102, 103, 104}; Curve Loop(102) = {105, 106, 107, 108};
ThruSections(2) = {101, 102};
// level 3: a drafted round boss (cone frustum) on level 2
Cone(3) = {2, 2, 2, 0, 0, 0.8, 0.7, 0.55};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2}; Volume{3}; Delete; };
