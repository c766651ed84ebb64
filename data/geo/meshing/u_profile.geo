// A U-shaped profile (3 x 2 with a 1 x 1 notch) extruded along z: a one-to-one sweep whose source
// and target are submapped U's.
//   gmsh u_profile.geo -2 -format msh41 -save_all -o u_profile.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
Point(1) = {0, 0, 0}; Point(2) = {3, 0, 0}; Point(3) = {3, 2, 0}; Point(4) = {2, 2, 0};
Point(5) = {2, 1, 0}; Point(6) = {1, 1, 0}; Point(7) = {1, 2, 0}; Point(8) = {0, 2, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7, 8};
Plane Surface(1) = {1};
Extrude {0, 0, 1.2} { Surface{1}; }
