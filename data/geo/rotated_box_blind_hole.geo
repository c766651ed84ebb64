// box_blind_hole.geo rotated by 0.7 rad about the oblique axis (1,2,3) through the origin.
// Same construction, so the same entity tags as box_blind_hole; sweep direction = rotated z.
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.4;
Box(1) = {0, 0, 0, 4, 3, 2};
Cylinder(2) = {2, 1.5, 0.8, 0, 0, 1.2, 0.6};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Rotate {{1, 2, 3}, {0, 0, 0}, 0.7} { Volume{3}; }
