// Benchmark part for multisweep: a block 10 x 6 x 2 with three round bosses of heights 1, 1.5 and
// 2 on its top, two blind holes from the bottom and a rectangular pocket in the top. One volume,
// many-to-many along z: eight caps on seven levels. The mesh size is the parameter h
// (gmsh multisweep_part.geo -setnumber h 0.2 -2 -format msh41 -save_all -o part.msh).
SetFactory("OpenCASCADE");
DefineConstant[ h = {0.3, Name "h"} ];
Mesh.MeshSizeMax = h;
Mesh.MeshSizeMin = h / 2;
Box(1) = {0, 0, 0, 10, 6, 2};
Cylinder(2) = {2, 2, 2, 0, 0, 1, 1};
Cylinder(3) = {5, 4, 2, 0, 0, 1.5, 0.8};
Cylinder(4) = {8, 2.5, 2, 0, 0, 2, 0.6};
BooleanUnion(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
Cylinder(6) = {2, 4.5, -0.1, 0, 0, 1.1, 0.5};
Cylinder(7) = {7.5, 5, -0.1, 0, 0, 0.9, 0.4};
Box(8) = {4, 0.8, 1.2, 2, 1.4, 1};
BooleanDifference(9) = { Volume{5}; Delete; }{ Volume{6, 7, 8}; Delete; };
