#!/usr/bin/env python3
"""Writes the surface triangles of a gmsh MSH 4.1 ASCII file as an OFF mesh (no surface ids).
Used to make data/mesh/*.off for the CGAL face-graph example:
    python3 data/tools/msh_to_off.py data/geo/box_blind_hole.msh data/mesh/box_blind_hole.off
"""
import sys

def main(src, dst):
    tok = open(src).read().split('\n')
    i = 0
    nodes, index, tris = [], {}, []
    while i < len(tok):
        line = tok[i].strip()
        if line == '$Nodes':
            nb, nn, _, _ = map(int, tok[i + 1].split()); i += 2
            for _ in range(nb):
                dim, tag, par, n = map(int, tok[i].split()); i += 1
                tags = [int(tok[i + k]) for k in range(n)]; i += n
                for k in range(n):
                    xyz = tok[i + k].split()[:3]
                    index[tags[k]] = len(nodes)
                    nodes.append(xyz)
                i += n
            continue
        if line == '$Elements':
            nb, ne, _, _ = map(int, tok[i + 1].split()); i += 2
            for _ in range(nb):
                dim, tag, typ, n = map(int, tok[i].split()); i += 1
                for k in range(n):
                    v = list(map(int, tok[i + k].split()))
                    if dim == 2 and typ == 2:
                        tris.append([index[x] for x in v[1:4]])
                i += n
            continue
        i += 1
    used = sorted({v for t in tris for v in t})
    remap = {v: k for k, v in enumerate(used)}
    with open(dst, 'w') as f:
        f.write('OFF\n%d %d 0\n' % (len(used), len(tris)))
        for v in used:
            f.write(' '.join(nodes[v]) + '\n')
        for t in tris:
            f.write('3 %d %d %d\n' % tuple(remap[x] for x in t))

if __name__ == '__main__':
    main(sys.argv[1], sys.argv[2])
