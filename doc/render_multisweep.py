# Pictures of doc/multisweep.md (matplotlib, Debian's python3-matplotlib):
#   /usr/bin/python3 doc/render_multisweep.py HEX.msh OUT.png TITLE BOTTOM_SURFACE_ID
# HEX.msh is what sweep_mesh writes. Left: the bottom cap seen from below, each quad coloured by the
# cap at the top of its piece (the first cap straight above it), the other caps' boundaries in black:
# every imprint is a line of the mesh. Middle: the boundary quads in 3-D. Right: the histogram of
# the hexahedra's scaled Jacobians.
import sys, math
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

import os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from read_msh41 import read_msh41, scaled_jacobian
nodes, quads, hexes = read_msh41(sys.argv[1])

def sj(h): return scaled_jacobian(nodes, h)

bottom = int(sys.argv[4])
zb = sum(nodes[q[0]][2] for q in quads[bottom]) / len(quads[bottom])
# the caps: surfaces whose quads are flat across z
def flat(s):
    zs = [nodes[n][2] for q in quads[s] for n in q]
    return max(zs) - min(zs) < 1e-6 * (1 + abs(max(zs)))
caps = [s for s in quads if s != bottom and flat(s)]
def inside(p, q):  # point in a quad seen along z (winding of the four edges)
    x = [nodes[n] for n in q]; s = 0
    for k in range(4):
        a, b = x[k], x[(k + 1) % 4]
        c = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        s += 1 if c > 0 else -1
    return abs(s) == 4
cap_z = {s: nodes[quads[s][0][0]][2] for s in caps}
palette = [(0.55, 0.7, 0.95), (0.95, 0.7, 0.45), (0.6, 0.85, 0.55), (0.9, 0.55, 0.6), (0.75, 0.6, 0.9), (0.95, 0.9, 0.5), (0.5, 0.85, 0.85), (0.8, 0.8, 0.8)]
colour = {}
for s in sorted(caps, key=lambda s: cap_z[s]): colour[s] = palette[len(colour) % len(palette)]
fig = plt.figure(figsize=(15, 4.8))
ax = fig.add_subplot(1, 3, 1)
for q in quads[bottom]:
    x = [nodes[n] for n in q]
    c = (sum(p[0] for p in x) / 4, sum(p[1] for p in x) / 4)
    above = [s for s in caps if cap_z[s] > zb and any(inside(c, qq) for qq in quads[s])]
    top = min(above, key=lambda s: cap_z[s]) if above else None
    ax.fill([p[0] for p in x], [p[1] for p in x], facecolor=colour.get(top, (1, 1, 1)), edgecolor='k', linewidth=0.2)
for s in caps:  # boundary edges of every other cap, projected
    cnt = {}
    for q in quads[s]:
        for k in range(4):
            e = tuple(sorted((q[k], q[(k + 1) % 4]))); cnt[e] = cnt.get(e, 0) + 1
    for e, n in cnt.items():
        if n == 1:
            a, b = nodes[e[0]], nodes[e[1]]
            ax.plot([a[0], b[0]], [a[1], b[1]], color='k', linewidth=1.2)
ax.set_aspect('equal'); ax.set_axis_off()
ax.set_title('bottom surface %d: pieces by their top cap' % bottom)
ax3 = fig.add_subplot(1, 3, 2, projection='3d')
polys = [[nodes[n] for n in q] for s in quads for q in quads[s]]
ax3.add_collection3d(Poly3DCollection(polys, facecolor=(0.75, 0.82, 0.95), edgecolor='k', linewidths=0.2))
xs = [p[0] for p in nodes.values()]; ys = [p[1] for p in nodes.values()]; zs = [p[2] for p in nodes.values()]
ax3.set_xlim(min(xs), max(xs)); ax3.set_ylim(min(ys), max(ys)); ax3.set_zlim(min(zs), max(zs))
ax3.set_box_aspect((max(xs) - min(xs), max(ys) - min(ys), max(zs) - min(zs)))
ax3.view_init(30, -60); ax3.set_axis_off()
ax3.set_title(sys.argv[3] + ': %d hexahedra' % len(hexes))
q = [sj(h) for h in hexes]
ax2 = fig.add_subplot(1, 3, 3)
ax2.hist(q, bins=[k / 20 for k in range(21)], color=(0.3, 0.45, 0.75), edgecolor='k')
ax2.set_xlabel('scaled Jacobian (Verdict)'); ax2.set_ylabel('hexahedra'); ax2.set_xlim(0, 1)
ax2.set_title('min %.3f, mean %.3f' % (min(q), sum(q) / len(q)))
fig.tight_layout(); fig.savefig(sys.argv[2], dpi=80)
