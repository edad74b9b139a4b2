# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every graph of the module equals the command-line program's on the bundled data and on
degenerate inputs; scipy agrees where its answer is right, and the cases where it is not are shown."""

from fractions import Fraction

import numpy as np
import pytest

import proximity_graphs as pg
from conftest import (cli_edges, cli_json, degenerate_sets_2d, degenerate_sets_3d, grid, read_points, run_cli)

# (CLI arguments, the module's call) for every graph.
GRAPHS = [
    (["delaunay"], lambda p: pg.delaunay_graph(p)),
    (["delaunay-triangulation"], lambda p: pg.delaunay_triangulation_edges(p)),
    (["gabriel"], lambda p: pg.gabriel_graph(p)),
    (["gabriel", "--closed"], lambda p: pg.gabriel_graph(p, "closed")),
    (["rng"], lambda p: pg.relative_neighborhood_graph(p)),
    (["rng", "--closed"], lambda p: pg.relative_neighborhood_graph(p, neighborhood="closed")),
    (["beta", "--beta", "1.5"], lambda p: pg.beta_skeleton(p, 1.5)),
    (["mst"], lambda p: pg.euclidean_minimum_spanning_tree(p)),
    (["sig"], lambda p: pg.sphere_of_influence_graph(p).edges),
    (["rsig", "--r", "3", "--prune", "1", "--virtual"], lambda p: pg.r_sphere_of_influence_graph(p, 3, prune=1).edges),
    (["rsig", "--r", "2", "--strict"], lambda p: pg.r_sphere_of_influence_graph(p, r=2, strict=True).edges),
    (["esig"], lambda p: pg.ellipsoidal_sphere_of_influence_graph(p).edges),
    (["udg", "--radius", "0.75"], lambda p: pg.unit_disk_graph(p, 0.75)),
    (["knn", "--k", "3", "--symmetric"], lambda p: pg.k_nearest_neighbor_graph(p, 3)),
    (["knn", "--k", "3", "--mutual"], lambda p: pg.k_nearest_neighbor_graph(p, 3, "mutual")),
    (["ncn", "--k", "2", "--symmetric"], lambda p: pg.k_nearest_neighbor_graph(p, 2, centroid=True)),
]
TRIANGULATION_BASED = ("delaunay", "delaunay-triangulation")


def check_against_cli(points, args, call):
    ours = call(points)
    theirs = cli_edges(run_cli(args + ["{p}"], [("p", points)]))
    assert ours.dtype == np.int64 and ours.ndim == 2 and ours.shape[1] == 2
    np.testing.assert_array_equal(ours, theirs)
    if len(ours):
        assert (ours[:, 0] < ours[:, 1]).all()
        assert (np.lexsort((ours[:, 1], ours[:, 0])) == np.arange(len(ours))).all()


@pytest.mark.parametrize("args,call", GRAPHS, ids=[" ".join(a) for a, _ in GRAPHS])
@pytest.mark.parametrize("data", ["two_curves_2d.txt", "clusters_2d.txt", "linked_rings_3d.txt"])
def test_bundled_data_equals_cli(data, args, call):
    points = read_points(data)
    if args[0] == "udg":
        args = ["udg", "--radius", "0.75" if points.shape[1] == 2 else "0.3"]
        call = lambda p: pg.unit_disk_graph(p, 0.75 if p.shape[1] == 2 else 0.3)  # noqa: E731
    check_against_cli(points, args, call)


@pytest.mark.parametrize("args,call", GRAPHS, ids=[" ".join(a) for a, _ in GRAPHS])
@pytest.mark.parametrize("name", sorted(degenerate_sets_2d()))
def test_degenerate_2d_equals_cli(name, args, call):
    points = degenerate_sets_2d()[name]
    if name in ("huge", "tiny") and args[0] == "udg":
        pytest.skip("the radius is for unit-scale sets")
    check_against_cli(points, args, call)


@pytest.mark.parametrize("args,call", GRAPHS, ids=[" ".join(a) for a, _ in GRAPHS])
@pytest.mark.parametrize("name", sorted(degenerate_sets_3d()))
def test_degenerate_3d_equals_cli(name, args, call):
    check_against_cli(degenerate_sets_3d()[name], args, call)


@pytest.mark.parametrize("args,call", [g for g in GRAPHS if g[0][0] not in TRIANGULATION_BASED],
                         ids=[" ".join(a) for a, _ in GRAPHS if a[0] not in TRIANGULATION_BASED])
def test_five_dimensions_equal_cli(args, call):
    rng = np.random.default_rng(5)
    points = np.vstack([rng.integers(0, 3, (60, 5)).astype(float), rng.random((40, 5))])
    check_against_cli(np.unique(points, axis=0), args, call)


def test_directed_lists_equal_cli():
    points = read_points("clusters_2d.txt")
    for args, lists in ((["knn", "--k", "4"], pg.k_nearest_neighbors(points, 4)),
                        (["ncn", "--k", "3"], pg.nearest_centroid_neighbors(points, 3))):
        pairs = cli_edges(run_cli(args + ["{p}"], [("p", points)]))
        assert lists.shape == (len(points), int(args[2]))
        expected = np.stack([np.repeat(np.arange(len(points)), lists.shape[1]), lists.reshape(-1)], axis=1)
        np.testing.assert_array_equal(expected, pairs)


def test_influence_graph_fields_equal_cli_json():
    points = read_points("two_curves_2d.txt")
    g = pg.r_sphere_of_influence_graph(points, r=2, prune=1)
    j = cli_json(run_cli(["rsig", "--r", "2", "--prune", "1", "--format", "json", "{p}"], [("p", points)]))
    np.testing.assert_array_equal(g.edges, np.array(j["edges"]))
    np.testing.assert_array_equal(np.flatnonzero(g.virtual), j["virtual"])   # positions of the virtual edges
    np.testing.assert_array_equal(g.radii, np.array(j["radius"]))
    assert g.prune_threshold == j["prune_threshold"]
    np.testing.assert_array_equal(g.real_edges, g.edges[~g.virtual])
    assert g.virtual.any() and (~g.virtual).any()
    e = pg.ellipsoidal_sphere_of_influence_graph(points)
    je = cli_json(run_cli(["esig", "--format", "json", "{p}"], [("p", points)]))
    np.testing.assert_array_equal(e.edges, np.array(je["edges"]))
    assert e.semi_axes.shape == (len(points), 2) and e.axes.shape == (len(points), 2, 2)


def test_exact_input_equals_cli_exact_input():
    # 1/3-spaced grid: not doubles; as exact rationals the grid's co-circular quadruples stay exact.
    rows = [[Fraction(i, 3), Fraction(j, 3)] for i in range(5) for j in range(5)]
    text = "".join(f"{x} {y}\n" for x, y in rows)
    for args, call in [(["gabriel"], lambda p: pg.gabriel_graph(p)), (["delaunay"], lambda p: pg.delaunay_graph(p)),
                       (["rng", "--closed"], lambda p: pg.relative_neighborhood_graph(p, "closed")),
                       (["udg", "--radius", "1/3"], lambda p: pg.unit_disk_graph(p, Fraction(1, 3)))]:
        ours = call(rows)
        theirs = cli_edges(run_cli([args[0], "--exact-input"] + args[1:] + ["{p}"], [("p", text)]))
        np.testing.assert_array_equal(ours, theirs)
    # Strings are exact too, and the same as the Fractions.
    np.testing.assert_array_equal(pg.gabriel_graph([[str(x), str(y)] for x, y in rows]), pg.gabriel_graph(rows))
    # The unit disk graph with the exact radius 1/3 joins the grid neighbours; exact.
    assert len(pg.unit_disk_graph(rows, Fraction(1, 3))) == 2 * 5 * 4


def test_big_integers_are_exact():
    big = 2 ** 60
    rows = [[big, 0], [big + 1, 0], [big, 1], [big + 1, 1], [big + 3, 5]]
    as_fractions = [[Fraction(x), Fraction(y)] for x, y in rows]
    np.testing.assert_array_equal(pg.gabriel_graph(rows), pg.gabriel_graph(as_fractions))
    # the square's two diagonals are open Gabriel edges: it is exact, doubles would merge the points
    assert {(0, 3), (1, 2)} <= set(map(tuple, pg.gabriel_graph(rows).tolist()))


def test_concurrency_and_threads_give_the_same_graph():
    points = read_points("linked_rings_3d.txt")
    a = pg.gabriel_graph(points, concurrency="sequential")
    # (a cap far above the cores is the cores: it must not make TBB reserve memory per thread)
    for kw in ({}, {"threads": 1}, {"threads": 2}, {"concurrency": "parallel", "threads": 0}, {"threads": 10 ** 8}):
        np.testing.assert_array_equal(pg.gabriel_graph(points, **kw), a)
    s = pg.r_sphere_of_influence_graph(points, 3, concurrency="sequential")
    p = pg.r_sphere_of_influence_graph(points, 3, threads=2)
    np.testing.assert_array_equal(s.edges, p.edges)
    np.testing.assert_array_equal(s.radii, p.radii)


def test_graph_returns_duplicate_groups():
    points = np.array([[0, 0], [1, 0], [0, 0], [0, 1], [1, 0]], dtype=float)
    g = pg.graph("gabriel", points)
    assert g.duplicate_groups == [[0, 2], [1, 4]]
    assert g.kind == "gabriel" and g.number_of_points == 5
    with pytest.raises(pg.InvalidInputError) as e:
        pg.gabriel_graph(points, duplicates="error")
    assert "coincid" in str(e.value) or "duplicate" in str(e.value)
    assert pg.graph("rsig", points, r=1).radii.shape == (5,)


def test_help_matches_cli_descriptions():
    kinds = pg.graph_kinds()
    assert set(kinds) >= {"delaunay", "gabriel", "rng", "beta", "mst", "sig", "rsig", "esig", "udg", "knn", "ncn"}
    help_text = run_cli(["gabriel", "--help"])
    for line in kinds["gabriel"]["description"].splitlines():
        assert line.strip() in help_text
        assert line.strip() in pg.gabriel_graph.__doc__
    assert "beta" in pg.beta_skeleton.__doc__ and "neighborhood" in pg.gabriel_graph.__doc__
    for f in (pg.delaunay_graph, pg.relative_neighborhood_graph, pg.euclidean_minimum_spanning_tree,
              pg.sphere_of_influence_graph, pg.r_sphere_of_influence_graph, pg.ellipsoidal_sphere_of_influence_graph,
              pg.unit_disk_graph, pg.k_nearest_neighbors, pg.nearest_centroid_neighbors, pg.verify_graph, pg.edit,
              pg.clean, pg.classify, pg.PointSetSurface):
        assert f.__doc__ and len(f.__doc__) > 80


# scipy: right in general position, wrong on co-circular points.
scipy_spatial = pytest.importorskip("scipy.spatial")


def scipy_delaunay_edges(points):
    tri = scipy_spatial.Delaunay(points)
    edges = set()
    for s in tri.simplices:
        for a in range(len(s)):
            for b in range(a + 1, len(s)):
                edges.add((min(s[a], s[b]), max(s[a], s[b])))
    return np.array(sorted(edges), dtype=np.int64)


@pytest.mark.parametrize("d", [2, 3])
def test_scipy_delaunay_agrees_in_general_position(d):
    points = np.random.default_rng(3 + d).random((500, d))
    np.testing.assert_array_equal(scipy_delaunay_edges(points), pg.delaunay_graph(points))
    np.testing.assert_array_equal(scipy_delaunay_edges(points), pg.delaunay_triangulation_edges(points))


def test_scipy_knn_agrees_without_ties():
    points = np.random.default_rng(1).random((1000, 3))
    _, idx = scipy_spatial.cKDTree(points).query(points, k=6)
    np.testing.assert_array_equal(idx[:, 1:], pg.k_nearest_neighbors(points, 5))


def test_scipy_fails_on_cocircular_grid():
    """On a grid every unit square is co-circular: the Delaunay graph has both diagonals, one
    triangulation (scipy's) one, and a Gabriel graph filtered from scipy's triangulation misses
    the other diagonal's open-Gabriel edges."""
    g = grid(10)
    ours = pg.delaunay_graph(g)
    theirs = scipy_delaunay_edges(g)
    assert len(ours) == 2 * 10 * 9 + 2 * 81  # grid edges and both diagonals of the 81 squares
    assert len(theirs) < len(ours)
    assert set(map(tuple, theirs.tolist())) < set(map(tuple, ours.tolist()))
    verdict = pg.verify_graph("delaunay", g, theirs)
    assert not verdict.equal and verdict.missing == len(ours) - len(theirs)
    # scipy's triangulation is one Delaunay triangulation: nothing it has is wrong
    assert pg.verify_graph("delaunay-triangulation", g, theirs).extra == 0
