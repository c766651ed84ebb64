// Two coaxial cylinders of different radii stacked on a plate: a conformal assembly (Coherence)
// in which the top face of the plate is shared... here: a cylinder on top of a box, sharing
// nothing but touching; plus a tube (annular) volume: periodic caps.
//   gmsh stacked_cylinders.geo -2 -format msh41 -save_all -o stacked_cylinders.msh
SetFactory("OpenCASCADE");
Mesh.MeshSizeMax = 0.2;
Cylinder(1) = {0, 0, 0, 0, 0, 1, 1.0};
Cylinder(2) = {0, 0, 1, 0, 0, 1.5, 1.0};
Coherence;
