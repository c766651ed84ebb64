// Block 4 x 3 x 2 with a through hole of radius 0.5 along x. Naming the top (z = 2) as source
// and the bottom (z = 0) as target makes the holed faces x = 0 and x = 4 and the hole wall
// linking surfaces, which no layering from top to bottom can mesh: an impossible request.
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 2};
Cylinder(2) = {-1, 1.5, 1, 6, 0, 0, 0.5};
BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};
Mesh.MeshSizeMax = 0.3;
