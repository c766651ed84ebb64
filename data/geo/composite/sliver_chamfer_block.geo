// A block [0,4]x[0,2]x[0,1] with a tapered chamfer along its top edge y = 2: a triangle from
// (0,2,1) to (4,1.8,1) and (4,2,0.85), tilted 37 degrees to the top, with a 4.3-degree corner
// at (0,2,1). Sweep z: the top and the chamfer are sources, meshed as one composite source.
// Built-in kernel (plane faces only).
// Regenerate: gmsh sliver_chamfer_block.geo -2 -format msh41 -save_all -clscale 1 -o sliver_chamfer_block.msh
Mesh.MeshSizeMax = 0.25;
Point(1) = {0, 0, 0}; Point(2) = {4, 0, 0}; Point(3) = {4, 2, 0}; Point(4) = {0, 2, 0};
Point(5) = {0, 0, 1}; Point(6) = {4, 0, 1}; Point(7) = {4, 1.8, 1}; Point(8) = {0, 2, 1};
Point(9) = {4, 2, 0.85};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Line(9) = {1, 5}; Line(10) = {2, 6}; Line(11) = {3, 9}; Line(12) = {4, 8};
Line(13) = {7, 9}; Line(14) = {9, 8};
Curve Loop(1) = {1, 2, 3, 4};        Plane Surface(1) = {1};   // bottom
Curve Loop(2) = {5, 6, 7, 8};        Plane Surface(2) = {2};   // top
Curve Loop(3) = {-7, 13, 14};        Plane Surface(3) = {3};   // chamfer
Curve Loop(4) = {1, 10, -5, -9};     Plane Surface(4) = {4};   // y = 0
Curve Loop(5) = {2, 11, -13, -6, -10}; Plane Surface(5) = {5}; // x = 4
Curve Loop(6) = {3, 12, -14, -11};   Plane Surface(6) = {6};   // y = 2
Curve Loop(7) = {4, 9, -8, -12};     Plane Surface(7) = {7};   // x = 0
Surface Loop(1) = {1, 2, 3, 4, 5, 6, 7};
Volume(1) = {1};
Physical Volume(1) = {1};
