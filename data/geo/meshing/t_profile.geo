// A T-shaped profile (a 3 x 0.8 bar on a 1 x 1.5 stem) extruded along z: a one-to-one sweep
// whose source and target are submapped T's (two reflex corners).
//   gmsh t_profile.geo -2 -format msh41 -save_all -o t_profile.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
Point(1) = {1, 0, 0}; Point(2) = {2, 0, 0}; Point(3) = {2, 1.5, 0}; Point(4) = {3, 1.5, 0};
Point(5) = {3, 2.3, 0}; Point(6) = {0, 2.3, 0}; Point(7) = {0, 1.5, 0}; Point(8) = {1, 1.5, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7, 8};
Plane Surface(1) = {1};
Extrude {0, 0, 1} { Surface{1}; }
