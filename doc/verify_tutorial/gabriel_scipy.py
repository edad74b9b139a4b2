# The Gabriel graph as it is often computed with scipy: the edges of scipy.spatial.Delaunay whose
# diametral ball holds no other point. Writes grid_points.txt and scipy_gabriel.txt; then
#   proximity_graph verify gabriel grid_points.txt scipy_gabriel.txt
# Needs Debian's python3-numpy and python3-scipy (run with /usr/bin/python3).
import numpy as np
from scipy.spatial import Delaunay, cKDTree
# A 10 x 10 integer grid, its Delaunay triangulation, and the usual Gabriel filter: keep a
# triangulation edge if no point is nearer to its midpoint than its ends.
pts = np.array([(x, y) for x in range(10) for y in range(10)], dtype=float)
tri = Delaunay(pts)
edges = set()
for s in tri.simplices:
    for a, b in ((s[0], s[1]), (s[1], s[2]), (s[0], s[2])):
        edges.add((min(a, b), max(a, b)))
tree = cKDTree(pts)
with open("grid_points.txt", "w") as f:
    for x, y in pts:
        f.write(f"{x:g} {y:g}\n")
with open("scipy_gabriel.txt", "w") as f:
    for a, b in sorted(edges):
        m = (pts[a] + pts[b]) / 2
        r = np.linalg.norm(pts[a] - pts[b]) / 2
        inside = [k for k in tree.query_ball_point(m, r * (1 - 1e-12)) if k not in (a, b)]
        if not inside:
            f.write(f"{a} {b}\n")
