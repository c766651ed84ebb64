// Three stacked boxes of shrinking size fused into ONE volume (wedding-cake):
// [0,6]x[0,4]x[0,1], [1,5]x[1,3]x[1,2], [2,4]x[1.5,2.5]x[2,3].
// Sweep z, many_to_one: sources = step faces at z=1 and z=2 and the top face z=3; target = bottom z=0.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 1};
Box(2) = {1, 1, 1, 4, 2, 1};
Box(3) = {2, 1.5, 2, 2, 1, 1};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
