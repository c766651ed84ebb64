// Plate 6 x 4 x 1 with a round boss on top (centre (2.5, 2), r 1, height 1) and a blind hole from
// the bottom (centre (3.8, 2.6), r 0.43, depth 0.5): seen along z the hole's circle passes the
// boss's foot 0.0025 outside it (touching, as drawn: 1.4318 between centres for radii summing to
// 1.43). Sweep z, many_to_many: no corner, no near point: two smooth outlines that nearly touch.
// Regenerate: gmsh boss_grazing_hole.geo -2 -format msh41 -save_all -clscale 1 -o boss_grazing_hole.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.3;
Box(1) = {0, 0, 0, 6, 4, 1};
Cylinder(2) = {2.5, 2, 1, 0, 0, 1, 1};
BooleanUnion(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Cylinder(4) = {3.8, 2.6, -0.1, 0, 0, 0.6, 0.43};
BooleanDifference(5) = { Volume{3}; Delete; }{ Volume{4}; Delete; };
