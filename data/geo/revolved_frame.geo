// A 1.2 x 1 rectangle with a 0.4 x 0.4 rectangular hole, in the plane y = 0 at distance 1 to 2.2
// from the z axis, revolved by 90 degrees about z: planar, cylindrical and annular linking
// surfaces (all mapped), source and target the two meridian faces. Swept hexahedra test.
//   gmsh revolved_frame.geo -2 -format msh41 -save_all -o revolved_frame.msh
SetFactory("OpenCASCADE");
Rectangle(1) = {1, 0, -0.5, 1.2, 1.0, 0.0};
Rectangle(2) = {1.4, 0.3, -0.5, 0.4, 0.4, 0.0};
BooleanDifference(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };
Rotate { {1,0,0}, {0,0,0}, Pi/2 } { Surface{3}; }
Extrude { {0,0,1}, {0,0,0}, Pi/2 } { Surface{3}; }
Mesh.MeshSizeMax = 0.12;
