// A solid cylinder (axis z, radius 5, height 10) with a rectangular notch cut into its side: the
// box [3.5,6.5]x[-1.5,1.5]x[3,7] leaves a window in the cylinder wall, on the wall's seam (x > 0,
// y = 0), bounded by two arcs (z 3 and 7) and two vertical lines (y = -1.5, 1.5). The cylinder
// wall is a periodic linking surface with one hole (Shepherd et al. 2000, §2.2.1).
// Sweep z, many_to_many: the bottom and the notch's ceiling (z 7) face down, the top and the
// notch's floor (z 3) face up.
// Regenerate: gmsh cylinder_window.geo -2 -format msh41 -save_all -clscale 1 -o cylinder_window.msh
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 10, 5};
Box(2) = {3.5, -1.5, 3, 3, 3, 4};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
