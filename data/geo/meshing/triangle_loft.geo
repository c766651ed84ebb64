// A loft between an equilateral triangle (60-degree corners, z = 0) and an isosceles triangle on the
// same base with a 140-degree apex (20-degree base corners, z = 1.5): a one-to-one sweep whose caps'
// sharpest corners differ (paved: the sharper cap; morphed: the other one).
// Regenerate (in data/geo/meshing): gmsh triangle_loft.geo -2 -format msh41 -save_all -o triangle_loft.msh
// (-setnumber flip 1 puts the sharp triangle at the bottom)
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
If(!Exists(flip))
  flip = 0;
EndIf
z0 = flip ? 1.5 : 0;
z1 = flip ? 0 : 1.5;
Point(1) = {0, 0, z0};
Point(2) = {2, 0, z0};
Point(3) = {1, Sqrt(3), z0};
Point(4) = {0, 0, z1};
Point(5) = {2, 0, z1};
Point(6) = {1, Tan(20 * Pi / 180), z1};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 1};
Line(4) = {4, 5};
Line(5) = {5, 6};
Line(6) = {6, 4};
Curve Loop(1) = {1, 2, 3};
Curve Loop(2) = {4, 5, 6};
ThruSections(1) = {1, 2};
