# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared helpers of the Python tests: the command-line program (PROXIMITY_GRAPH), the bundled
data (PROXIMITY_GRAPHS_DATA), and point sets that are hard for inexact code."""

import json
import os
import subprocess
import tempfile
from fractions import Fraction

import numpy as np
import pytest


def data_dir():
    d = os.environ.get("PROXIMITY_GRAPHS_DATA")
    if not d:
        pytest.skip("PROXIMITY_GRAPHS_DATA is not set")
    return d


def cli_program():
    p = os.environ.get("PROXIMITY_GRAPH")
    if not p or not os.path.exists(p):
        pytest.skip("PROXIMITY_GRAPH (the command-line program) is not set")
    return p


def write_points(points, path):
    with open(path, "w") as f:
        for row in points:
            f.write(" ".join(str(x) if isinstance(x, Fraction) else repr(float(x)) for x in row) + "\n")


def run_cli(args, files=(), expect=0):
    """Runs the program; `files` are (name, points or text) written to a temporary directory and
    substituted for {name} in args; `expect` the exit status (or a tuple of them). Returns stdout."""
    with tempfile.TemporaryDirectory() as tmp:
        paths = {}
        for name, content in files:
            path = os.path.join(tmp, name)
            if isinstance(content, str):
                with open(path, "w") as f:
                    f.write(content)
            else:
                write_points(content, path)
            paths[name] = path
        argv = [cli_program()] + [a.format(**paths) for a in args]
        r = subprocess.run(argv, capture_output=True, text=True)
        expected = expect if isinstance(expect, tuple) else (expect,)
        assert r.returncode in expected, (argv, r.returncode, r.stderr)
        return r.stdout


def cli_edges(stdout):
    rows = [line.split()[:2] for line in stdout.splitlines() if line.strip()]
    return np.array(rows, dtype=np.int64).reshape(-1, 2)


def cli_json(stdout):
    return json.loads(stdout)


def read_points(name):
    return np.loadtxt(os.path.join(data_dir(), name), comments="#")


def grid(n, d=2, step=1.0):
    axes = [np.arange(n) * step] * d
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, d)


def cocircular(m=12, radius=5.0):
    """m points on a circle with exact rational coordinates (Pythagorean triples scaled), as doubles."""
    triples = [(3, 4), (4, 3), (0, 5), (5, 0)]
    pts = set()
    for a, b in triples:
        for sa in (1, -1):
            for sb in (1, -1):
                pts.add((sa * a, sb * b))
    return np.array(sorted(pts), dtype=np.float64)[:m] * (radius / 5.0)


def degenerate_sets_2d():
    rng = np.random.default_rng(7)
    g = grid(6)
    dup = np.vstack([g[:10], g[:4]])
    line = np.stack([np.arange(9.0), 2 * np.arange(9.0)], axis=1)
    ulp = g + np.where(rng.random(g.shape) < 0.3, np.spacing(np.maximum(np.abs(g), 1.0)), 0.0)
    huge = rng.random((40, 2)) * 1e150
    tiny = rng.random((40, 2)) * 1e-150
    return {"grid": g, "duplicates": dup, "collinear": line, "cocircular": np.vstack([cocircular(), [[0.0, 0.0]]]),
            "ulp": ulp, "huge": huge, "tiny": tiny, "random": rng.random((200, 2))}


def degenerate_sets_3d():
    rng = np.random.default_rng(11)
    g = grid(4, 3)
    plane = np.hstack([rng.integers(0, 5, (40, 2)).astype(float), np.zeros((40, 1))])
    return {"cube_grid": g, "coplanar": np.unique(plane, axis=0), "duplicates": np.vstack([g[:9], g[:3]]),
            "random": rng.random((300, 3))}
