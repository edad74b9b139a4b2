#!/usr/bin/env python3
"""Writes the SVG figures of the Proximity_graphs user manual into this directory.

    python3 doc/fig/make_figures.py

Standard library only. The graphs drawn in the figures are computed here by brute force in exact
rational arithmetic (fractions.Fraction), straight from the definitions of the manual; this is
independent of the C++ library and is meant for the pictures only. The output is deterministic.
"""

import math
import os
import random
from fractions import Fraction as Q

HERE = os.path.dirname(os.path.abspath(__file__))

INK = "#1b1b1b"
EDGE = "#2f5d9a"
HILITE = "#c0392b"
REGION = "#f2c14e"
REGION2 = "#7fb3d5"
GREY = "#9a9a9a"


# --------------------------------------------------------------------------------------------
# Exact predicates (manual, section "Neighbourhood Policies"), points are tuples of Fractions
# or ints
# --------------------------------------------------------------------------------------------

def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def D(a, b):
    """Squared distance."""
    d = sub(a, b)
    return dot(d, d)


def gabriel_kills(p, q, v, closed=False):
    s = dot(sub(v, p), sub(v, q))
    return s < 0 or (closed and s == 0)


def lune_kills(p, q, v, beta, closed=False):
    a = beta * dot(sub(v, p), sub(q, p)) - D(p, v)
    b = beta * dot(sub(v, q), sub(p, q)) - D(q, v)
    if closed:
        return a >= 0 and b >= 0
    return a > 0 and b > 0


def pairs(n):
    for i in range(n):
        for j in range(i + 1, n):
            yield i, j


def delaunay_graph(pts):
    """Empty-circle graph of 2D points: pq is an edge iff some circle through p and q has no point
    strictly inside. Centres c = m + t*n on the bisector; each other point v requires
    |c-v|^2 >= |c-p|^2, which is linear in t:  t * 2 n.(p-v) >= |m-p|^2 - |m-v|^2."""
    edges = []
    for i, j in pairs(len(pts)):
        p, q = pts[i], pts[j]
        m = ((p[0] + q[0]) / Q(2), (p[1] + q[1]) / Q(2))
        n = (-(q[1] - p[1]), q[0] - p[0])
        lo, hi, ok = None, None, True
        for k, v in enumerate(pts):
            if k in (i, j):
                continue
            a = 2 * dot(n, sub(p, v))
            b = D(m, p) - D(m, v)
            if a == 0:
                if b > 0:
                    ok = False
                    break
            elif a > 0:
                lo = b / a if lo is None else max(lo, b / a)
            else:
                hi = b / a if hi is None else min(hi, b / a)
            if lo is not None and hi is not None and lo > hi:
                ok = False
                break
        if ok:
            edges.append((i, j))
    return edges


def filtered(pts, candidates, kills):
    return [(i, j) for i, j in candidates
            if not any(kills(pts[i], pts[j], v) for k, v in enumerate(pts) if k not in (i, j))]


def gabriel_graph(pts, closed=False):
    return filtered(pts, pairs(len(pts)), lambda p, q, v: gabriel_kills(p, q, v, closed))


def beta_skeleton(pts, beta, closed=False):
    return filtered(pts, pairs(len(pts)), lambda p, q, v: lune_kills(p, q, v, beta, closed))


def emst(pts):
    """Kruskal on exact squared lengths, ties by the index pair."""
    parent = list(range(len(pts)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    tree = []
    for i, j in sorted(pairs(len(pts)), key=lambda e: (D(pts[e[0]], pts[e[1]]), e)):
        a, b = find(i), find(j)
        if a != b:
            parent[a] = b
            tree.append((i, j))
    return sorted(tree)


# --------------------------------------------------------------------------------------------
# SVG helpers
# --------------------------------------------------------------------------------------------

class Svg:
    def __init__(self, width, height):
        self.w, self.h = width, height
        self.items = []

    def add(self, s):
        self.items.append(s)

    def line(self, a, b, color=EDGE, width=1.6, dash=None):
        d = ' stroke-dasharray="%s"' % dash if dash else ""
        self.add('<line x1="%.2f" y1="%.2f" x2="%.2f" y2="%.2f" stroke="%s" stroke-width="%.2f"%s/>'
                 % (a[0], a[1], b[0], b[1], color, width, d))

    def circle(self, c, r, fill="none", stroke=INK, width=1.2, dash=None, opacity=1.0):
        d = ' stroke-dasharray="%s"' % dash if dash else ""
        self.add('<circle cx="%.2f" cy="%.2f" r="%.2f" fill="%s" fill-opacity="%.2f" stroke="%s" '
                 'stroke-width="%.2f"%s/>' % (c[0], c[1], r, fill, opacity, stroke, width, d))

    def polygon(self, pts, fill=REGION, stroke=INK, width=1.2, opacity=0.5, dash=None):
        d = ' stroke-dasharray="%s"' % dash if dash else ""
        self.add('<polygon points="%s" fill="%s" fill-opacity="%.2f" stroke="%s" stroke-width="%.2f"%s/>'
                 % (" ".join("%.2f,%.2f" % p for p in pts), fill, opacity, stroke, width, d))

    def dot(self, c, r=3.5, color=INK):
        self.circle(c, r, fill=color, stroke=color, width=0.5)

    def text(self, c, s, size=14, anchor="middle", color=INK, italic=False):
        st = ' font-style="italic"' if italic else ""
        self.add('<text x="%.2f" y="%.2f" font-family="Helvetica, Arial, sans-serif" font-size="%d" '
                 'text-anchor="%s" fill="%s"%s>%s</text>' % (c[0], c[1], size, anchor, color, st, s))

    def write(self, name):
        path = os.path.join(HERE, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write('<?xml version="1.0" encoding="UTF-8"?>\n')
            f.write('<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d">\n'
                    % (self.w, self.h, self.w, self.h))
            f.write('<rect width="100%" height="100%" fill="white"/>\n')
            for it in self.items:
                f.write(it + "\n")
            f.write("</svg>\n")
        print("wrote", os.path.relpath(path))


def lune_outline(p, q, beta, samples=90):
    """Boundary of the beta-lune of p, q (screen coordinates) as a polygon: the intersection of
    the balls of radius beta*d/2 centred at (1-beta/2)p + (beta/2)q and (1-beta/2)q + (beta/2)p."""
    d = math.dist(p, q)
    r = beta * d / 2
    ux, uy = (q[0] - p[0]) / d, (q[1] - p[1]) / d
    m = ((p[0] + q[0]) / 2, (p[1] + q[1]) / 2)
    if beta == 1:
        return [(m[0] + r * math.cos(2 * math.pi * k / (2 * samples)),
                 m[1] + r * math.sin(2 * math.pi * k / (2 * samples))) for k in range(2 * samples)]
    c1 = (p[0] + beta / 2 * (q[0] - p[0]), p[1] + beta / 2 * (q[1] - p[1]))  # ball through p
    c2 = (q[0] + beta / 2 * (p[0] - q[0]), q[1] + beta / 2 * (p[1] - q[1]))  # ball through q
    # half-angle of the arc of each ball that bounds the lune, seen from its centre
    half = math.acos((beta - 1) / beta)
    out = []
    base1 = math.atan2(-uy, -ux)  # from c1 towards p
    for k in range(samples + 1):
        a = base1 - half + 2 * half * k / samples
        out.append((c1[0] + r * math.cos(a), c1[1] + r * math.sin(a)))
    base2 = math.atan2(uy, ux)  # from c2 towards q
    for k in range(samples + 1):
        a = base2 - half + 2 * half * k / samples
        out.append((c2[0] + r * math.cos(a), c2[1] + r * math.sin(a)))
    return out


# --------------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------------

def fig_gabriel_ball():
    s = Svg(360, 250)
    p, q = (80, 140), (280, 140)
    m = (180, 140)
    s.circle(m, 100, fill=REGION, opacity=0.35, stroke=INK)
    s.line(p, q, color=GREY, width=1.2, dash="5,4")
    v, w = (200, 95), (230, 30)
    s.line(v, p, color=HILITE, width=1, dash="3,3")
    s.line(v, q, color=HILITE, width=1, dash="3,3")
    for c, name, off in ((p, "p", (-14, 5)), (q, "q", (14, 5)), (v, "v", (10, -6)), (w, "w", (12, -4))):
        s.dot(c, color=HILITE if name == "v" else INK)
        s.text((c[0] + off[0], c[1] + off[1]), name, italic=True)
    s.dot(m, r=2, color=GREY)
    s.text((180, 160), "(p+q)/2", size=11, color=GREY)
    s.write("gabriel_ball.svg")


def fig_rng_lune():
    s = Svg(380, 300)
    p, q = (130, 150), (250, 150)
    s.circle(p, 120, stroke=GREY, dash="4,4")
    s.circle(q, 120, stroke=GREY, dash="4,4")
    s.polygon(lune_outline(p, q, 2.0), fill=REGION, opacity=0.45)
    s.line(p, q, color=GREY, width=1.2, dash="5,4")
    v = (175, 95)
    s.line(v, p, color=HILITE, width=1, dash="3,3")
    s.line(v, q, color=HILITE, width=1, dash="3,3")
    for c, name, off in ((p, "p", (-12, 18)), (q, "q", (12, 18)), (v, "v", (10, -6))):
        s.dot(c, color=HILITE if name == "v" else INK)
        s.text((c[0] + off[0], c[1] + off[1]), name, italic=True)
    s.write("rng_lune.svg")


def fig_beta_lunes():
    s = Svg(420, 310)
    p, q = (150, 155), (270, 155)
    colours = [(3.0, "#d6eaf8"), (2.0, REGION2), (1.5, REGION), (1.0, "#e67e22")]
    for beta, col in colours:
        s.polygon(lune_outline(p, q, beta), fill=col, opacity=0.55, width=1.0)
    s.line(p, q, color=INK, width=1.2)
    for c, name, off in ((p, "p", (-14, 5)), (q, "q", (14, 5))):
        s.dot(c)
        s.text((c[0] + off[0], c[1] + off[1]), name, italic=True)
    # labels at the top of each lune, h = (d/2) sqrt(2 beta - 1)
    d = math.dist(p, q)
    for beta, _ in colours:
        h = d / 2 * math.sqrt(2 * beta - 1)
        s.text((210, 155 - h - 4), "\u03b2 = %g" % beta, size=12)
    s.write("beta_lunes.svg")


def fig_open_closed_square():
    pts = [(0, 0), (1, 0), (1, 1), (0, 1)]
    s = Svg(520, 270)
    for panel, closed in ((0, False), (1, True)):
        ox, oy, sc = 60 + panel * 260, 40, 160
        scr = [(ox + sc * x, oy + sc * (1 - y)) for x, y in pts]
        s.circle((ox + sc / 2, oy + sc / 2), sc / math.sqrt(2), stroke=GREY, dash="4,4")
        for i, j in gabriel_graph(pts, closed):
            diagonal = (i + j) % 2 == 0
            s.line(scr[i], scr[j], color=HILITE if diagonal else EDGE, width=2)
        for c in scr:
            s.dot(c, r=4)
        s.text((ox + sc / 2, 258), "%s policy: %d edges"
               % ("closed" if closed else "open", len(gabriel_graph(pts, closed))), size=13)
    s.write("open_closed_square.svg")


def fig_grid():
    """4x4 grid: the open Gabriel graph has both diagonals of every cell, a triangulation one."""
    pts = [(x, y) for y in range(4) for x in range(4)]
    gg_open = gabriel_graph(pts, closed=False)
    gg_closed = gabriel_graph(pts, closed=True)
    dg = delaunay_graph(pts)
    assert sorted(gg_open) == sorted(dg)  # every cell is a co-circular group
    assert len(gg_open) == 24 + 18 and len(gg_closed) == 24
    s = Svg(560, 270)
    titles = ("open Gabriel graph = Delaunay graph", "one Delaunay triangulation")
    for panel in (0, 1):
        ox, oy, sc = 50 + panel * 280, 30, 60
        scr = [(ox + sc * x, oy + sc * (3 - y)) for x, y in pts]
        edges = gg_open if panel == 0 else gg_closed + [(i, i + 5) for i in range(11) if i % 4 != 3]
        for i, j in edges:
            diagonal = pts[i][0] != pts[j][0] and pts[i][1] != pts[j][1]
            s.line(scr[i], scr[j], color=HILITE if diagonal else EDGE, width=1.8)
        for c in scr:
            s.dot(c)
        s.text((ox + 1.5 * sc, 258), titles[panel], size=13)
    s.write("gabriel_grid.svg")


def fig_rng_counterexample():
    """The RNG counterexample (manual, section "Algorithms"): the triangulation edge 6-7 has point 3
    in its lune; 3 is adjacent to neither."""
    pts = [(32, 80), (5, 37), (5, 79), (7, 53), (23, 88), (30, 12), (60, 83), (61, 13)]
    dg = delaunay_graph(pts)
    assert (6, 7) in dg
    assert lune_kills(pts[6], pts[7], pts[3], 2)
    assert all(e not in dg for e in ((3, 6), (3, 7)))
    # no Delaunay neighbour of 6 or 7 lies in the lune: a neighbour-only test keeps the edge
    nbrs = {k for e in dg for k in e if 6 in e or 7 in e} - {6, 7}
    assert not any(lune_kills(pts[6], pts[7], pts[k], 2) for k in nbrs)
    rng = beta_skeleton(pts, 2)
    assert (6, 7) not in rng
    s = Svg(300, 330)
    sc, ox, oy = 3.6, 30, 10

    def scr(p):
        return (ox + sc * p[0], oy + sc * (92 - p[1]))

    s.polygon(lune_outline(scr(pts[6]), scr(pts[7]), 2.0), fill=REGION, opacity=0.35, width=1)
    for i, j in dg:
        e = (i, j)
        s.line(scr(pts[i]), scr(pts[j]), color=HILITE if e == (6, 7) else EDGE,
               width=2.4 if e == (6, 7) else 1.3)
    for k, p in enumerate(pts):
        s.dot(scr(p), r=4, color=HILITE if k == 3 else INK)
        c = scr(p)
        s.text((c[0] + (12 if k in (6, 7) else -10), c[1] - 6), str(k), size=13)
    s.write("rng_counterexample.svg")


def fig_family():
    """The graphs of the package on 60 random points (integer coordinates, exact arithmetic)."""
    rnd = random.Random(20260)
    pts = []
    while len(pts) < 60:
        p = (rnd.randint(0, 1000), rnd.randint(0, 1000))
        if p not in pts:
            pts.append(p)
    qp = [(Q(x), Q(y)) for x, y in pts]
    graphs = [("Delaunay graph", delaunay_graph(qp)),
              ("Gabriel graph", gabriel_graph(qp)),
              ("\u03b2-skeleton, \u03b2 = 1.5", beta_skeleton(qp, Q(3, 2))),
              ("relative neighbourhood graph", beta_skeleton(qp, 2)),
              ("minimum spanning tree", emst(qp))]
    sets = [set(g) for _, g in graphs]
    for a, b in zip(sets[1:], sets):
        assert a <= b  # the inclusion chain
    s = Svg(978, 285)
    size, pad = 160, 10
    for k, (title, edges) in enumerate(graphs):
        ox, oy = 15 + k * (size + 2 * pad + 12), 40

        def scr(p):
            return (ox + pad + size * p[0] / 1000, oy + pad + size * (1 - p[1] / 1000))

        s.add('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#dddddd"/>'
              % (ox, oy, size + 2 * pad, size + 2 * pad))
        for i, j in edges:
            s.line(scr(pts[i]), scr(pts[j]), width=1.1)
        for p in pts:
            s.dot(scr(p), r=2.2)
        s.text((ox + pad + size / 2, oy - 12), title, size=12)
        s.text((ox + pad + size / 2, oy + size + 2 * pad + 18), "%d edges" % len(edges), size=12)
    s.text((489, 272), "60 random points; each graph is a subgraph of the one on its left", size=13)
    s.write("pg_family.svg")


if __name__ == "__main__":
    fig_gabriel_ball()
    fig_rng_lune()
    fig_beta_lunes()
    fig_open_closed_square()
    fig_grid()
    fig_rng_counterexample()
    fig_family()
