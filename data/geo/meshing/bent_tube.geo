// Bent tubes (rotational sweeps whose linking surfaces are strongly curved): volume 1, a tube
// (annulus of radii 0.3 and 0.5) revolved 270 degrees about the z axis at distance 1.2, a
// torus-sector ring whose two walls are periodic and whose end faces are close in space but
// three quarters of a turn apart along the sweep; volume 2, a square bar (0.3 x 0.3) revolved 90
// degrees at distance 0.45 in the remaining quarter (its four walls mapped: two cylinder sectors
// and two annular sectors).
//   gmsh bent_tube.geo -2 -format msh41 -save_all -o bent_tube.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.1;
Disk(1) = {1.2, 0, 0, 0.5};
Disk(2) = {1.2, 0, 0, 0.3};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }
Rotate {{1, 0, 0}, {0, 0, 0}, Pi/2} { Surface{1}; }
Extrude {{0, 0, 1}, {0, 0, 0}, 3*Pi/2} { Surface{1}; }
Rectangle(20) = {0.3, -0.15, 0, 0.3, 0.3};
Rotate {{1, 0, 0}, {0, 0, 0}, Pi/2} { Surface{20}; }
Rotate {{0, 0, 1}, {0, 0, 0}, -Pi/2} { Surface{20}; }
Extrude {{0, 0, 1}, {0, 0, 0}, Pi/2} { Surface{20}; }
