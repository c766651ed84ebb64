// The same block with its top split from (0,2,1) to (4,0.5,1): the corner there is 20.6
// degrees, no sliver; the two top faces stay separate sources (a many-to-one sweep).
// Regenerate: gmsh sliver_split_negative.geo -2 -format msh41 -save_all -clscale 1 -o sliver_split_negative.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 4, 2, 1};
Point(100) = {0, 2, 1};
Point(101) = {4, 0.5, 1};
Line(100) = {100, 101};
BooleanFragments{ Volume{1}; Delete; }{ Curve{100}; Delete; }
