import sys, math
sys.path.insert(0, '/work/shared/tools/meshcheck')
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
nodes = {}; quads = []; hexes = []
with open(sys.argv[1]) as f:
    lines = f.read().split('\n')
i = 0
while i < len(lines):
    if lines[i] == '$Nodes':
        nb = int(lines[i+1].split()[0]); i += 2
        for b in range(nb):
            d, e, p, n = map(int, lines[i].split()); i += 1
            tags = [int(x) for x in lines[i:i+n]]; i += n
            for t in tags:
                nodes[t] = tuple(map(float, lines[i].split())); i += 1
        continue
    if lines[i] == '$Elements':
        nb = int(lines[i+1].split()[0]); i += 2
        for b in range(nb):
            d, e, t, n = map(int, lines[i].split()); i += 1
            for k in range(n):
                v = list(map(int, lines[i].split()))[1:]; i += 1
                (quads if t == 3 else hexes if t == 5 else []).append(v)
        continue
    i += 1
def sub(a,b): return (a[0]-b[0],a[1]-b[1],a[2]-b[2])
def cross(a,b): return (a[1]*b[2]-a[2]*b[1],a[2]*b[0]-a[0]*b[2],a[0]*b[1]-a[1]*b[0])
def dot(a,b): return a[0]*b[0]+a[1]*b[1]+a[2]*b[2]
def norm(a): return math.sqrt(dot(a,a))
F = [[0,1,3,4],[1,2,0,5],[2,3,1,6],[3,0,2,7],[4,7,5,0],[5,4,6,1],[6,5,7,2],[7,6,4,3]]
def sj(h):
    x = [nodes[n] for n in h]; m = 1e9
    for f in F:
        a,b,c = sub(x[f[1]],x[f[0]]), sub(x[f[2]],x[f[0]]), sub(x[f[3]],x[f[0]])
        l = norm(a)*norm(b)*norm(c); m = min(m, dot(cross(a,b),c)/l if l > 0 else 0)
    return m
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
