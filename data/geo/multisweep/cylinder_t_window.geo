// A solid cylinder (axis z, radius 5, height 10) with a T-shaped notch cut into its side (y > 0):
// a stem [-1,1]x[3,6]x[3,6] under a wider bar [-2.5,2.5]x[3,6]x[6,8]. The window it leaves in the
// cylinder wall (a periodic linking surface with one hole, Shepherd et al. 2000, §2.2.1) has
// vertices at four angles about the axis: the bar's top arc runs over the two bar floors' arcs and
// the stem's floor arc, so its nodes must fall on their columns (Interval_options::hole_columns).
// Sweep z, many_to_many: the bottom and the bar's ceiling (z 8) face down, the top, the stem's
// floor (z 3) and the bar's two floors (z 6) face up.
// Regenerate: gmsh cylinder_t_window.geo -2 -format msh41 -save_all -clscale 1 -o cylinder_t_window.msh
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 10, 5};
Box(2) = {-1, 3, 3, 2, 3, 3};
Box(3) = {-2.5, 3, 6, 5, 3, 2};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Volume{3}; Delete; }
