// A cube [0,2]^3 with a hemisphere (radius 0.6) standing on the centre of its top face, fused
// into ONE volume. Not sweepable: the dome and the top face meet at a 270 degree fold, so no
// layer of hexahedra can follow both as one source (Shepherd et al. 2000, §2.2.1 step 2 would
// have to forge that fold into a Side curve).
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.25;
Box(1) = {0, 0, 0, 2, 2, 2};
Sphere(2) = {1, 1, 2, 0.6};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
