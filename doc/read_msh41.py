# The nodes, quads (by surface entity) and hexahedra of an MSH 4.1 ASCII file as sweep_mesh writes
# it; used by the doc pictures' scripts.
def read_msh41(path):
    nodes = {}; quads = {}; hexes = []
    lines = open(path).read().split('\n')
    i = 0
    while i < len(lines):
        if lines[i] == '$Nodes':
            nb = int(lines[i + 1].split()[0]); i += 2
            for b in range(nb):
                d, e, p, n = map(int, lines[i].split()); i += 1
                tags = [int(x) for x in lines[i:i + n]]; i += n
                for t in tags:
                    nodes[t] = tuple(map(float, lines[i].split())); i += 1
            continue
        if lines[i] == '$Elements':
            nb = int(lines[i + 1].split()[0]); i += 2
            for b in range(nb):
                d, e, t, n = map(int, lines[i].split()); i += 1
                for k in range(n):
                    v = list(map(int, lines[i].split()))[1:]; i += 1
                    if t == 3: quads.setdefault(e, []).append(v)
                    elif t == 5: hexes.append(v)
            continue
        i += 1
    return nodes, quads, hexes


def scaled_jacobian(nodes, h):
    """Verdict's scaled Jacobian of a hexahedron (corners in gmsh order), over its eight corners."""
    def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
    def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    F = [[0, 1, 3, 4], [1, 2, 0, 5], [2, 3, 1, 6], [3, 0, 2, 7], [4, 7, 5, 0], [5, 4, 6, 1], [6, 5, 7, 2], [7, 6, 4, 3]]
    x = [nodes[n] for n in h]; m = 1e9
    for f in F:
        a, b, c = sub(x[f[1]], x[f[0]]), sub(x[f[2]], x[f[0]]), sub(x[f[3]], x[f[0]])
        l = (dot(a, a) * dot(b, b) * dot(c, c)) ** 0.5
        m = min(m, dot(cross(a, b), c) / l if l > 0 else 0)
    return m
