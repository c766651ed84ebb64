// A non-convex (L-shaped, with a reflex corner) profile extruded along an oblique direction
// (the linking surfaces are parallelograms).
//   gmsh l_profile.geo -2 -format msh41 -save_all -o l_profile.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Point(1) = {0, 0, 0}; Point(2) = {3, 0, 0}; Point(3) = {3, 1, 0}; Point(4) = {1.2, 1, 0};
Point(5) = {1.2, 2.5, 0}; Point(6) = {0, 2.5, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
Extrude {0.4, 0.3, 1.5} { Surface{1}; }
