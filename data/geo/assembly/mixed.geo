// An assembly mixing sweepable and non-sweepable volumes: a box carrying a cylinder carrying a
// cone (the cone has no chain and cannot be swept). Fragmented: neighbours share their contact disks.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {-1, -1, 0, 2, 2, 1};
Cylinder(2) = {0, 0, 1, 0, 0, 1, 0.5};
Cone(3) = {0, 0, 2, 0, 0, 1, 0.5, 0};
BooleanFragments{ Volume{1:3}; Delete; }{}
