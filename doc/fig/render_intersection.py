#!/usr/bin/env python3
"""Draws two point clouds and what `proximity_graph intersect-clouds` found as an SVG, for the
figures of the README and the manual.

    python3 doc/fig/render_intersection.py A.xyz B.xyz OUT.svg [--points FILE] [--polylines FILE]
                                           [--yaw DEGREES] [--pitch DEGREES] [--title TEXT] [--every K]

The manual's and the README's figure (doc/fig/intersection_kitten.svg) is drawn from what the
example point_cloud_intersection writes when given a folder:

    build/bin/point_cloud_intersection data /tmp/fig
    python3 doc/fig/render_intersection.py /tmp/fig/kitten_a.xyz /tmp/fig/kitten_b.xyz \
        doc/fig/intersection_kitten.svg --points /tmp/fig/kitten_points.txt \
        --polylines /tmp/fig/kitten_lines.txt --yaw 20 --pitch 15 --every 2 --size 420 \
        --title "the kitten and a turned copy: approximate (red) and precise (black) points"

A.xyz and B.xyz: x y z per line (more numbers are ignored), B already in A's frame. --points: the
program's default output (x y z kind f_a f_b): approximate points in red, precise ones in black.
--polylines: its --format polylines output, drawn as dark lines. The clouds are rotated (yaw about
the vertical axis, then pitch), projected orthographically and painted back to front, A grey and B
blue, fainter farther away; --every K draws every K-th point of each cloud only. Standard library
only; the output is deterministic.
"""
import argparse
import math


def read_rows(path):
    rows = []
    with open(path) as f:
        for line in f:
            t = line.split("#")[0].split()
            if len(t) >= 3:
                rows.append(t)
    return rows


def rotate(p, yaw, pitch):
    x, y, z = p
    c, s = math.cos(yaw), math.sin(yaw)
    x, z = c * x + s * z, -s * x + c * z
    c, s = math.cos(pitch), math.sin(pitch)
    y, z = c * y - s * z, s * y + c * z
    return x, y, z


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("out")
    ap.add_argument("--points")
    ap.add_argument("--polylines")
    ap.add_argument("--yaw", type=float, default=30)
    ap.add_argument("--pitch", type=float, default=20)
    ap.add_argument("--title", default="")
    ap.add_argument("--size", type=int, default=360)
    ap.add_argument("--every", type=int, default=1)
    args = ap.parse_args()
    yaw, pitch = math.radians(args.yaw), math.radians(args.pitch)

    def view(p):
        # z up in the data, y up in the drawing
        x, y, z = p
        return rotate((x, z, -y), yaw, pitch)

    items = []  # (depth, kind, data)
    for cloud, path in ((0, args.a), (1, args.b)):
        for t in read_rows(path)[::args.every]:
            q = view(tuple(float(v) for v in t[:3]))
            items.append((q[2], "cloud", (cloud, q)))
    if args.points:
        for t in read_rows(args.points):
            q = view(tuple(float(v) for v in t[:3]))
            items.append((q[2] - 1e9, "point", (t[3] if len(t) > 3 else "approximate", q)))
    lines = []
    if args.polylines:
        for t in read_rows(args.polylines):
            n = int(t[0])
            lines.append([view(tuple(float(v) for v in t[1 + 3 * i:4 + 3 * i])) for i in range(n)])
    xs = [it[2][1][0] for it in items]
    ys = [it[2][1][1] for it in items]
    zs = [it[2][1][2] for it in items if it[1] == "cloud"]
    lo_x, hi_x, lo_y, hi_y = min(xs), max(xs), min(ys), max(ys)
    lo_z, hi_z = min(zs), max(zs)
    size = args.size
    scale = 0.9 * size / max(hi_x - lo_x, hi_y - lo_y)
    top = 24 if args.title else 0

    def xy(q):
        return (size / 2 + scale * (q[0] - (lo_x + hi_x) / 2), top + size / 2 - scale * (q[1] - (lo_y + hi_y) / 2))

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{size + top}" '
           f'viewBox="0 0 {size} {size + top}">', f'<rect width="{size}" height="{size + top}" fill="white"/>']
    if args.title:
        out.append(f'<text x="{size / 2}" y="16" font-family="sans-serif" font-size="13" '
                   f'text-anchor="middle">{args.title}</text>')
    # farther first: larger depth is nearer the viewer after the rotation
    for depth, kind, data in sorted(items, key=lambda it: it[0]):
        if kind != "cloud":
            continue
        cloud, q = data
        near = (q[2] - lo_z) / (hi_z - lo_z) if hi_z > lo_z else 1
        shade = int(215 - 90 * near)
        colour = f"rgb({shade},{shade},{shade})" if cloud == 0 else f"rgb({shade - 60},{shade - 20},255)"
        x, y = xy(q)
        out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="1.1" fill="{colour}"/>')
    for line in lines:
        pts = " ".join(f"{xy(q)[0]:.1f},{xy(q)[1]:.1f}" for q in line)
        out.append(f'<polyline points="{pts}" fill="none" stroke="rgb(120,0,0)" stroke-width="1.5"/>')
    for depth, kind, data in items:
        if kind != "point":
            continue
        which, q = data
        x, y = xy(q)
        if which == "precise":
            out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="1.6" fill="black"/>')
        else:
            out.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="2.4" fill="rgb(220,30,30)"/>')
    out.append("</svg>")
    with open(args.out, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
