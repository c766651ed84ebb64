// Block 4 x 3 x 2 with every edge rounded (radius 0.4): the corners become spherical patches.
// Sweepable from its top layer (top face, the four top fillets, the four corner patches) to its
// bottom layer, the four side faces and four vertical fillets linking. Every curve between
// layers is a tangency (180 degrees), so automatic detection cannot see the sweep (Shepherd et al. 2000, §1,
// "the edges and corners of a cube may be rounded off"; Figure 16).
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 3, 2};
e() = Abs(Boundary{Surface{Abs(Boundary{Volume{1};})};});
Fillet{1}{e()}{0.4}
Mesh.MeshSizeMax = 0.35;
