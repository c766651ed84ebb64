// Three stacked cylinders of shrinking radius (Shepherd et al. 2000, §3.2, Figures 12-15),
// fragmented so that neighbours share their contact disks. Bottom tier: radius 2, z in [0,1];
// middle: radius 1.4, z in [1,2]; top: radius 0.8, z in [2,3].
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.5;
Cylinder(1) = {0, 0, 0, 0, 0, 1, 2};
Cylinder(2) = {0, 0, 1, 0, 0, 1, 1.4};
Cylinder(3) = {0, 0, 2, 0, 0, 1, 0.8};
BooleanFragments{ Volume{1:3}; Delete; }{}
