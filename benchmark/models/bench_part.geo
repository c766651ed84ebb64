// Benchmark part: plate 10 x 6 x 2 (z-extrusion) with four through holes (r 0.5),
// a central blind hole (r 1, depth 1, from the top) and a rounded slot through hole.
// Sweepable along z, many_to_one (sources: top face + blind-hole floor; target: bottom face).
// The surface mesh size is Mesh.MeshSizeMax (= 1) times -clscale: run
//   gmsh bench_part.geo -2 -format msh41 -save_all -clscale CS -o OUT.msh
// (see make_models.sh for the clscale values giving 0.1 / 0.5 / 1 / 2 million triangles).
SetFactory("OpenCASCADE");
Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = 1;
Mesh.MeshSizeFromCurvature = 0;
Box(1) = {0, 0, 0, 10, 6, 2};
Cylinder(2) = {1.2, 1.2, -1, 0, 0, 4, 0.5};
Cylinder(3) = {8.8, 1.2, -1, 0, 0, 4, 0.5};
Cylinder(4) = {1.2, 4.8, -1, 0, 0, 4, 0.5};
Cylinder(5) = {8.8, 4.8, -1, 0, 0, 4, 0.5};
Cylinder(6) = {5, 3, 1, 0, 0, 2, 1};          // blind hole, floor at z = 1
Box(7) = {2.8, 2.4, -1, 0.6, 1.2, 4};            // straight part of a slot
Cylinder(8) = {3.1, 2.4, -1, 0, 0, 4, 0.3};      // slot round ends
Cylinder(9) = {3.1, 3.6, -1, 0, 0, 4, 0.3};
BooleanDifference(10) = { Volume{1}; Delete; }{ Volume{2:9}; Delete; };
