# The relative neighbourhood graph by its definition in floating point, on points with exact
# ties: Pythagorean triples scaled by k, so that the squared distances are not all doubles.
# Writes tie_points.txt and float_rng.txt; then
#   proximity_graph verify rng tie_points.txt float_rng.txt
# Needs Debian's python3-numpy and python3-scipy (run with /usr/bin/python3).
import numpy as np
from scipy.spatial.distance import cdist

k = 815143525
base = [(0, 0), (5, 0), (3, 4), (4, 3), (0, 5), (-3, 4), (-4, -3), (8, 6), (6, 8), (10, 0), (5, 12), (12, 5),
        (13, 0), (9, 12), (15, 0)]
pts = np.array([(k * x, k * y) for x, y in base], dtype=float)
d = cdist(pts, pts)
n = len(pts)
with open("tie_points.txt", "w") as f:
    for x, y in pts:
        f.write(f"{int(x)} {int(y)}\n")
with open("float_rng.txt", "w") as f:
    for p in range(n):
        for q in range(p + 1, n):
            if not any(max(d[p, v], d[q, v]) < d[p, q] for v in range(n) if v != p and v != q):
                f.write(f"{p} {q}\n")
