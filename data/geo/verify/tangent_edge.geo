// Block 4 x 3 x 2 with one rounded edge (the top edge along x at y = 0, radius 0.6). Swept along
// z with sources {top face, fillet} and the bottom as target, the side face y = 0 is a linking
// surface tangent to the fillet (a source): verification must treat the tangency as a 90 degree
// End curve (Shepherd et al. 2000, Figure 16).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 2};
Fillet{1}{10}{0.6}
Mesh.MeshSizeMax = 0.3;
