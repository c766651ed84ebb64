// A pulley: a disc (r 3, z 0 to 0.8) with a hub (r 1.2) standing out 0.6 on both sides, a
// bore (r 0.5) and a keyway (0.3 wide, to y 0.65) through the hub.
// Sweep z, many_to_many: {disc top, hub top} against {disc bottom, hub bottom}. The hub's rim
// above the disc and its rim below it are the two loops of one circle seen along z, on walls of
// their own: one loop of the arrangement.
// Regenerate: gmsh pulley_hub_keyway.geo -2 -format msh41 -save_all -clscale 1 -o pulley_hub_keyway.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Cylinder(1) = {0, 0, 0, 0, 0, 0.8, 3};
Cylinder(2) = {0, 0, -0.6, 0, 0, 2.0, 1.2};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {0, 0, -0.7, 0, 0, 2.2, 0.5};
Box(5) = {-0.15, 0.3, -0.7, 0.3, 0.35, 2.2};
BooleanDifference(6) = { Volume{3}; Delete; }{ Volume{4, 5}; Delete; };
