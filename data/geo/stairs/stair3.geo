// Staircase of 3 steps fused into ONE volume: profile in x-z, extruded over y in [0,4].
// Steps [0,6]x[0,1], [0,4]x[1,2], [0,2]x[2,3]. The faces y=0 and y=4 are staircase polygons
// (10 vertices: 7 End, 3 Corner) spanning all three levels; they are submappable linking surfaces.
// Sweep z, many_to_one: sources = the treads z=1, z=2, z=3; target = the bottom z=0.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.4;
Box(1) = {0, 0, 0, 6, 4, 1};
Box(2) = {0, 0, 1, 4, 4, 1};
Box(3) = {0, 0, 2, 2, 4, 1};
BooleanUnion(4) = { Volume{1}; Delete; }{ Volume{2, 3}; Delete; };
