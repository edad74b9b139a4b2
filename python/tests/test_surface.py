# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""PointSetSurface gives the command-line program's values, projections and ray hits, bit for
bit, sequentially and in parallel."""

import os

import numpy as np
import pytest

import proximity_graphs as pg
from conftest import data_dir, run_cli


def kitten():
    return np.loadtxt(os.path.join(data_dir(), "scans", "kitten.xyz"))


def queries(cloud, m=600, seed=2):
    rng = np.random.default_rng(seed)
    base = cloud[rng.integers(0, len(cloud), m), :3]
    return base + rng.normal(scale=0.01, size=base.shape)


def parse(stdout, columns):
    rows = [line.split() for line in stdout.splitlines()]
    values = np.array([[float(x) for x in r[:columns]] for r in rows])
    return values, [r[columns:] for r in rows]


@pytest.mark.parametrize("with_normals", [True, False])
@pytest.mark.parametrize("options,cli", [
    ({}, []),
    ({"distance": "euclidean", "kernel": "wendland"}, ["--distance", "euclidean", "--kernel", "wendland"]),
    ({"graph": "esig", "r": 4, "boundary": False}, ["--graph", "esig", "--r", "4", "--no-boundary"]),
])
def test_surface_equals_cli(with_normals, options, cli):
    data = kitten()
    cloud = data if with_normals else data[:, :3]
    q = queries(data)
    s = pg.PointSetSurface(cloud[:, :3], cloud[:, 3:] if with_normals else None, **options)
    assert len(s) == len(cloud) and s.has_oriented_normals
    files = [("cloud", cloud), ("q", q)]
    f, _ = parse(run_cli(["evaluate"] + cli + ["-q", "{cloud}", "{q}"], files), 1)
    np.testing.assert_array_equal(s(q), f[:, 0])
    p, status = parse(run_cli(["project", "--status"] + cli + ["-q", "{cloud}", "{q}"], files), 3)
    ours = s.project(q)
    np.testing.assert_array_equal(ours.points, p)
    assert ours.status == [x[0] for x in status]
    assert ours.status.count("converged") > len(q) // 2
    rays = np.hstack([q, -q])   # towards the origin, inside the kitten
    h, _ = parse(run_cli(["intersect"] + cli + ["-q", "{cloud}", "{r}"], [("cloud", cloud), ("r", rays)]), 3)
    hits = s.intersect(rays[:, :3], rays[:, 3:])
    np.testing.assert_array_equal(hits, h)
    assert np.isfinite(hits).all(axis=1).sum() > len(q) // 2


def test_parallel_queries_are_identical():
    data = kitten()
    q = queries(data, 3000, seed=9)
    a = pg.PointSetSurface(data[:, :3], concurrency="sequential")
    b = pg.PointSetSurface(data[:, :3], threads=2)
    ea, eb = a.evaluate(q), b.evaluate(q)
    for field in ("value", "raw_value", "average", "normal", "bandwidth", "sampling_radius", "support", "inside"):
        np.testing.assert_array_equal(getattr(ea, field), getattr(eb, field))
    assert ea.fit == eb.fit
    pa, pb = a.project(q), b.project(q)
    np.testing.assert_array_equal(pa.points, pb.points)
    assert pa.status == pb.status
    np.testing.assert_array_equal(pa.evaluations, pb.evaluations)
    np.testing.assert_array_equal(a.intersect(q, -q), b.intersect(q, -q))


def test_surface_accessors():
    data = kitten()
    s = pg.PointSetSurface(data[:, :3])
    b = s.bbox
    assert len(b) == 6 and all(b[k] <= data[:, k].min() and b[k + 3] >= data[:, k].max() for k in range(3))
    assert s.sampling_radius().shape == (len(data),) and (s.spacing() > 0).all()
    assert not s.isolated().any() and s.sampled_area > 0
    e = s.evaluate(data[:5, :3])
    assert e.average.shape == (5, 3) and e.fit == ["plane"] * 5
    np.testing.assert_allclose(np.linalg.norm(e.normal, axis=1), 1, rtol=1e-12)


def test_surface_errors():
    data = kitten()
    with pytest.raises(pg.InvalidInputError):
        pg.PointSetSurface(data[:, :2])
    with pytest.raises(pg.InvalidInputError):
        pg.PointSetSurface(data[:, :3], data[:10, 3:])
    with pytest.raises(pg.InvalidInputError):
        pg.PointSetSurface(data[:, :3], kernel="box")
    with pytest.raises(pg.InvalidInputError):
        pg.PointSetSurface(data[:, :3], eta=0)
    with pytest.raises(pg.InvalidInputError):
        pg.PointSetSurface(data[:3, :3])          # fewer than r + 1 points
    zero = data[:, 3:].copy()
    zero[42] = 0
    with pytest.raises(pg.InvalidInputError) as e:
        pg.PointSetSurface(data[:, :3], zero)
    assert e.value.row == 42
    s = pg.PointSetSurface(data[:, :3])
    rays = np.ones((4, 3))
    rays[2] = 0
    with pytest.raises(pg.InvalidInputError) as e:
        s.intersect(np.zeros((4, 3)), rays)
    assert e.value.row == 2
    bad = np.zeros((3, 3))
    bad[1, 2] = np.inf
    with pytest.raises(pg.InvalidInputError) as e:
        s.evaluate(bad)
    assert e.value.row == 1
