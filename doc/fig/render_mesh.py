#!/usr/bin/env python3
"""Draws a triangle mesh (OFF) as a flat-shaded SVG, for the figures of the README and the manual.

    python3 doc/fig/render_mesh.py MESH.off OUT.svg [--yaw DEGREES] [--pitch DEGREES] [--z-up]

The mesh is rotated (yaw about the vertical axis, then pitch), projected orthographically, and its
triangles are painted back to front (painter's algorithm, enough for the closed meshes drawn here),
each shaded by the cosine between its normal and a light over the viewer's left shoulder.
Standard library only; the output is deterministic.
"""
import math
import sys


def read_off(path):
    with open(path) as f:
        tokens = [t for line in f for t in line.split("#")[0].split()]
    if not tokens or tokens[0] != "OFF":
        raise SystemExit(f"{path}: not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    at = 4
    vertices = []
    for _ in range(nv):
        vertices.append(tuple(float(x) for x in tokens[at:at + 3]))
        at += 3
    faces = []
    for _ in range(nf):
        k = int(tokens[at])
        faces.append(tuple(int(i) for i in tokens[at + 1:at + 1 + k]))
        at += 1 + k
    return vertices, faces


def rotate(p, yaw, pitch):
    # y is up in the drawing: rotate about y (yaw), then about x (pitch).
    x, y, z = p
    c, s = math.cos(yaw), math.sin(yaw)
    x, z = c * x + s * z, -s * x + c * z
    c, s = math.cos(pitch), math.sin(pitch)
    y, z = c * y - s * z, s * y + c * z
    return x, y, z


def main():
    args = sys.argv[1:]
    z_up = "--z-up" in args
    args = [a for a in args if a != "--z-up"]
    yaw, pitch = 30.0, -20.0
    for name in ("--yaw", "--pitch"):
        if name in args:
            i = args.index(name)
            value = float(args[i + 1])
            del args[i:i + 2]
            yaw, pitch = (value, pitch) if name == "--yaw" else (yaw, value)
    if len(args) != 2:
        raise SystemExit(__doc__)
    vertices, faces = read_off(args[0])
    # The drawing is y-up; a z-up model is turned first.
    points = [rotate((x, z, -y) if z_up else (x, y, z), math.radians(yaw), math.radians(pitch)) for x, y, z in vertices]
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    size = 480.0
    scale = 0.9 * size / max(max(xs) - min(xs), max(ys) - min(ys))
    cx, cy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
    light = (-0.4, 0.5, 0.77)
    norm = math.sqrt(sum(c * c for c in light))
    light = tuple(c / norm for c in light)
    drawn = []
    for f in faces:
        a, b, c = (points[i] for i in f[:3])
        u = tuple(b[k] - a[k] for k in range(3))
        v = tuple(c[k] - a[k] for k in range(3))
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        length = math.sqrt(sum(x * x for x in n)) or 1.0
        n = tuple(x / length for x in n)
        if n[2] <= 0:  # facing away (outward-oriented mesh, viewer on +z)
            continue
        shade = 0.25 + 0.75 * max(0.0, sum(n[k] * light[k] for k in range(3)))
        depth = (a[2] + b[2] + c[2]) / 3
        drawn.append((depth, shade, (a, b, c)))
    drawn.sort(key=lambda d: d[0])
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{size:.0f}" height="{size:.0f}" '
           f'viewBox="0 0 {size:.0f} {size:.0f}">',
           f'<rect width="{size:.0f}" height="{size:.0f}" fill="#ffffff"/>']
    for _, shade, tri in drawn:
        grey = int(40 + 200 * shade)
        colour = f"#{grey:02x}{min(255, grey + 8):02x}{min(255, grey + 20):02x}"
        d = " ".join(f"{size / 2 + scale * (p[0] - cx):.1f},{size / 2 - scale * (p[1] - cy):.1f}" for p in tri)
        out.append(f'<polygon points="{d}" fill="{colour}" stroke="{colour}" stroke-width="0.4"/>')
    out.append("</svg>")
    with open(args[1], "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
