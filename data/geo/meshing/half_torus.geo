// A D-shaped bar revolved 270 degrees about the z axis: the profile is a half disk of radius 0.4
// (its flat side facing the axis at distance 0.8) in the plane y = 0. Its curved wall is a mapped
// surface bounded by two half circles (the profile at both ends) and two arcs of revolution; it
// bends both ways (a half torus), so a transfinite interpolation of its sides in 3-D falls inside
// the bar, where the closest points of the wall are near its edges. The flat wall is a cylinder
// sector.
//   gmsh half_torus.geo -2 -format msh41 -save_all -o half_torus.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.1;
Circle(1) = {0.8, 0, 0, 0.4, -Pi/2, Pi/2};
Point(10) = {0.8, -0.4, 0};
Point(11) = {0.8, 0.4, 0};
Line(2) = {11, 10};
Curve Loop(1) = {1, 2};
Plane Surface(1) = {1};
Rotate {{1, 0, 0}, {0, 0, 0}, Pi/2} { Surface{1}; }
Extrude {{0, 0, 1}, {0, 0, 0}, 3*Pi/2} { Surface{1}; }
