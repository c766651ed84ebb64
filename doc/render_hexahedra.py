import sys, math
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
import os
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from read_msh41 import read_msh41, scaled_jacobian
nodes, by_surface, hexes = read_msh41(sys.argv[1])
quads = [q for s in by_surface for q in by_surface[s]]
def sj(h): return scaled_jacobian(nodes, h)
q = [sj(h) for h in hexes]
fig = plt.figure(figsize=(11,4.6))
ax = fig.add_subplot(1,2,1, projection='3d')
polys = [[nodes[n] for n in qq] for qq in quads]
ax.add_collection3d(Poly3DCollection(polys, facecolor=(0.75,0.82,0.95), edgecolor='k', linewidths=0.25))
xs=[p[0] for p in nodes.values()]; ys=[p[1] for p in nodes.values()]; zs=[p[2] for p in nodes.values()]
ax.set_xlim(min(xs),max(xs)); ax.set_ylim(min(ys),max(ys)); ax.set_zlim(min(zs),max(zs)); ax.set_box_aspect((max(xs)-min(xs),max(ys)-min(ys),max(zs)-min(zs)))
ax.view_init(25, -60); ax.set_axis_off()
ax.set_title(sys.argv[3] + ': %d hexahedra' % len(hexes))
ax2 = fig.add_subplot(1,2,2)
ax2.hist(q, bins=[i/20 for i in range(21)], color=(0.3,0.45,0.75), edgecolor='k')
ax2.set_xlabel('scaled Jacobian (Verdict)'); ax2.set_ylabel('hexahedra'); ax2.set_xlim(0,1)
ax2.set_title('min %.3f, mean %.3f' % (min(q), sum(q)/len(q)))
fig.tight_layout(); fig.savefig(sys.argv[2], dpi=90)
