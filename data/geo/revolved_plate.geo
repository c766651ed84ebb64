// As revolved_frame.geo with a round hole (radius 0.25): the hole wall is a periodic toroidal
// linking surface. Swept hexahedra test.
//   gmsh revolved_plate.geo -2 -format msh41 -save_all -o revolved_plate.msh
SetFactory("OpenCASCADE");
Rectangle(1) = {1, 0, -0.5, 1.2, 1.0, 0.0};
Disk(2) = {1.6, 0.5, -0.5, 0.25};
BooleanDifference(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };
Rotate { {1,0,0}, {0,0,0}, Pi/2 } { Surface{3}; }
Extrude { {0,0,1}, {0,0,0}, Pi/2 } { Surface{3}; }
Mesh.MeshSizeMax = 0.12;
