// Box 6 x 4 x 2 with a blind hole from the top (centre (1.5,2), r 0.4, floor at z 1) and two
// closed cavities inside the material: a cylinder (centre (3.5,2), r 0.4, z 0.6 to 1.4) and a
// sphere (centre (5,2,1), r 0.4), each a closed inner shell of the volume.
// Not sweepable: a void in the material joined to the outer boundary by no curve (detection
// names both cavities' surfaces).
// Regenerate: gmsh block_cavities.geo -2 -format msh41 -save_all -clscale 1 -o block_cavities.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 2};
Cylinder(2) = {1.5, 2, 1, 0, 0, 1.1, 0.4};
Cylinder(3) = {3.5, 2, 0.6, 0, 0, 0.8, 0.4};
Sphere(4) = {5, 2, 1, 0.4};
BooleanDifference(5) = { Volume{1}; Delete; }{ Volume{2, 3, 4}; Delete; };
