# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks, from Python, a Gabriel graph computed the usual way with scipy (the edges of
scipy.spatial.Delaunay whose diametral ball holds no other point) against the true graph, and
prints every difference with its certificate.

Run: PYTHONPATH=build/python /usr/bin/python3 examples/python/verify_scipy_gabriel.py
"""

import numpy as np
from scipy.spatial import Delaunay, cKDTree

import proximity_graphs as pg

# A 10 x 10 integer grid: every unit square is co-circular.
pts = np.array([(x, y) for x in range(10) for y in range(10)], dtype=float)
tri, tree = Delaunay(pts), cKDTree(pts)
edges = {(min(a, b), max(a, b)) for s in tri.simplices for a, b in ((s[0], s[1]), (s[1], s[2]), (s[0], s[2]))}
scipy_gabriel = []
for a, b in sorted(edges):
    m, r = (pts[a] + pts[b]) / 2, np.linalg.norm(pts[a] - pts[b]) / 2
    if not [k for k in tree.query_ball_point(m, r * (1 - 1e-12)) if k not in (a, b)]:
        scipy_gabriel.append((a, b))

for policy in ("open", "closed"):
    v = pg.verify_graph("gabriel", pts, np.array(scipy_gabriel), neighborhood=policy)
    print(f"{policy} Gabriel graph: candidate {v.candidate_edges} edges, true {v.true_edges}: "
          f"{v.missing} missing, {v.extra} extra")
    for r in v.reports[:3]:
        why = f"site {r.witnesses[0]} ({r.reason})" if r.witnesses else r.reason
        print(f"  {r.verdict} {r.i} {r.j}: {why}")
# The candidate is one Delaunay triangulation's worth of diagonals: as triangulation edges it passes.
print("as Delaunay triangulation edges:", pg.verify_graph("delaunay-triangulation", pts, np.array(list(edges))).equal)
