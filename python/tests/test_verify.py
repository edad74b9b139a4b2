# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""verify_graph() gives the command-line program's verdicts and certificates."""

import numpy as np
import pytest

import proximity_graphs as pg
from conftest import cli_json, degenerate_sets_2d, grid, read_points, run_cli


def compare(kind, args, points, edges, **params):
    ours = pg.verify_graph(kind, points, edges, **params)
    text = "".join(f"{i} {j}\n" for i, j in np.asarray(edges).tolist())
    j = cli_json(run_cli(["verify", kind] + args + ["--format", "json", "--exact-values", "{p}", "{e}"],
                         [("p", points), ("e", text)], expect=(0, 1)))
    assert ours.equal == j["equal"]
    for key in ("candidate_edges", "true_edges", "missing", "extra", "repeated", "misranked"):
        assert getattr(ours, key) == j[key], key
    assert len(ours.reports) == len(j["differences"])
    for r, d in zip(ours.reports, j["differences"]):
        assert (r.verdict, r.i, r.j) == (d["verdict"], d["i"], d["j"])
        if "reason" in d:
            assert r.reason == d["reason"]
        if "witnesses" in d:
            assert r.witnesses == d["witnesses"]
        if "values" in d:
            assert r.values == d["values"]
    return ours


def damaged(edges, rng, n):
    """The edges with some removed, some added, one repeated and one reversed."""
    keep = rng.random(len(edges)) > 0.1
    added = rng.integers(0, n, (8, 2))
    added = added[added[:, 0] != added[:, 1]]
    e = np.vstack([edges[keep], added, edges[:1]])
    e[-2] = e[-2][::-1]
    return e


@pytest.mark.parametrize("kind,args,params,build", [
    ("gabriel", [], {}, lambda p: pg.gabriel_graph(p)),
    ("gabriel", ["--closed"], {"neighborhood": "closed"}, lambda p: pg.gabriel_graph(p, "closed")),
    ("rng", [], {}, lambda p: pg.relative_neighborhood_graph(p)),
    ("beta", ["--beta", "1.5"], {"beta": 1.5}, lambda p: pg.beta_skeleton(p, 1.5)),
    ("delaunay", [], {}, lambda p: pg.delaunay_graph(p)),
    ("rsig", ["--r", "2"], {"r": 2}, lambda p: pg.r_sphere_of_influence_graph(p, 2).edges),
    ("udg", ["--radius", "0.1"], {"radius": 0.1}, None),
    ("mst", [], {}, lambda p: pg.euclidean_minimum_spanning_tree(p)),
    ("knn", ["--k", "3", "--symmetric"], {"k": 3, "symmetry": "symmetric"}, lambda p: pg.k_nearest_neighbor_graph(p, 3)),
])
@pytest.mark.parametrize("name", ["random", "grid", "duplicates", "cocircular"])
def test_verify_equals_cli(kind, args, params, build, name):
    points = degenerate_sets_2d()[name]
    if kind == "udg":
        radius = 0.1 if name == "random" else 1.0
        params, args = {"radius": radius}, ["--radius", repr(radius)]
        build = lambda p: pg.unit_disk_graph(p, radius)  # noqa: E731
    edges = build(points)
    assert compare(kind, args, points, edges, **params).equal
    bad = damaged(edges, np.random.default_rng(len(points)), len(points))
    v = compare(kind, args, points, bad, **params)
    assert not v.equal and v.repeated >= 1


def test_directed_lists_verify():
    points = read_points("clusters_2d.txt")[:300]
    lists = pg.k_nearest_neighbors(points, 4)
    pairs = np.stack([np.repeat(np.arange(len(points)), 4), lists.reshape(-1)], axis=1)
    assert pg.verify_graph("knn", points, pairs, k=4).equal
    swapped = pairs.copy()
    swapped[[0, 1]] = swapped[[1, 0]]
    v = compare("knn", ["--k", "4"], points, swapped, k=4)
    assert v.misranked == 2 and not v.equal


def test_extra_gabriel_edge_has_a_witness():
    points = [[0, 0], [2, 0], [1, 0.5], [5, 5]]
    v = pg.verify_graph("gabriel", points, [[0, 1]])
    extra = [r for r in v.reports if r.verdict == "extra"]
    assert len(extra) == 1 and extra[0].reason == "site_inside" and extra[0].witnesses == [2]
    assert extra[0].values == ["-3/4"]  # (v - i).(v - j), negative inside the ball
    assert bool(v) is False and bool(pg.verify_graph("gabriel", points, pg.gabriel_graph(points))) is True


def test_verify_errors_name_the_edge():
    points = grid(3)
    with pytest.raises(pg.InvalidInputError) as e:
        pg.verify_graph("gabriel", points, [[0, 1], [1, 9]])
    assert e.value.row == 1
    with pytest.raises(pg.InvalidInputError) as e:
        pg.verify_graph("gabriel", points, [[0, 1], [2, 2]])
    assert e.value.row == 1
    with pytest.raises(pg.InvalidInputError) as e:
        pg.verify_graph("gabriel", points, [[0, 1], [-1, 2]])
    assert e.value.row == 1
    with pytest.raises(TypeError):
        pg.verify_graph("gabriel", points, np.array([[0.0, 1.0]]))
    with pytest.raises(pg.InvalidInputError):
        pg.verify_graph("gabriel", points, np.array([0, 1, 2]))
    assert pg.verify_graph("gabriel", points, np.zeros((0, 2), dtype=int)).missing == len(pg.gabriel_graph(points))
