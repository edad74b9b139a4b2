# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Arguments: array types and shapes, exact numbers, parameter ranges, errors with their row,
and the interpreter lock released during a construction."""

import threading
import time
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import proximity_graphs as pg

SQUARE = [[0, 0], [1, 0], [0, 1], [1, 1], [3, 3]]


def test_array_types_are_taken_without_rounding():
    expected = pg.gabriel_graph(np.array(SQUARE, dtype=np.float64))
    for points in (SQUARE, tuple(map(tuple, SQUARE)), np.array(SQUARE, dtype=np.int32),
                   np.array(SQUARE, dtype=np.uint8), np.array(SQUARE, dtype=np.float32),
                   np.asfortranarray(np.array(SQUARE, dtype=float)), np.array(SQUARE, dtype=float)[::1],
                   np.array(SQUARE, dtype=object), [[Fraction(x), Decimal(y)] for x, y in SQUARE],
                   [[str(x), str(y)] for x, y in SQUARE]):
        np.testing.assert_array_equal(pg.gabriel_graph(points), expected)
    # a strided view
    wide = np.zeros((5, 4))
    wide[:, ::2] = SQUARE
    np.testing.assert_array_equal(pg.gabriel_graph(wide[:, ::2]), expected)
    # "0.3" is 3/10 exactly; the double 0.3 is a little below 3/10
    exact = [["0", "0"], ["0.3", "0"]]
    assert len(pg.unit_disk_graph(exact, "0.3")) == 1
    assert len(pg.unit_disk_graph(exact, Fraction(3, 10))) == 1
    assert len(pg.unit_disk_graph(exact, 0.3)) == 0
    assert len(pg.unit_disk_graph([[0.0, 0.0], [0.3, 0.0]], 0.3)) == 1


def test_results_are_numpy_arrays():
    e = pg.gabriel_graph(SQUARE)
    assert e.dtype == np.int64 and e.shape[1] == 2 and e.flags.c_contiguous
    knn = pg.k_nearest_neighbors(SQUARE, 2)
    assert knn.shape == (5, 2) and knn.dtype == np.int64
    g = pg.r_sphere_of_influence_graph(SQUARE, 1)
    assert g.virtual.dtype == np.bool_ and g.radii.dtype == np.float64 and g.radii.shape == (5,)
    assert pg.gabriel_graph([[0, 0], [1, 1]]).tolist() == [[0, 1]]


@pytest.mark.parametrize("points,row,words", [
    ([[0, 0], [1, float("nan")], [2, 2]], 1, "not finite"),
    ([[0, 0], [1, float("inf")], [2, 2]], 1, "not finite"),
    ([[0, 0], [1, 1, 1], [2, 2]], 1, "coordinates"),
    ([[0, 0], [1, "x"], [2, 2]], 1, "not a number"),
    ([[0, 0], [1, True], [2, 2]], 1, "boolean"),
    ([[0, 0], [1, "1/0"], [2, 2]], 1, "not a number"),
])
def test_bad_points_name_their_row(points, row, words):
    with pytest.raises(pg.InvalidInputError) as e:
        pg.gabriel_graph(points)
    assert e.value.row == row and words in str(e.value) and isinstance(e.value, ValueError)


def test_bad_shapes_and_types():
    with pytest.raises(pg.InvalidInputError):
        pg.gabriel_graph(np.zeros(6))                  # one-dimensional
    with pytest.raises(pg.InvalidInputError):
        pg.gabriel_graph(np.zeros((2, 2, 2)))
    with pytest.raises(pg.InvalidInputError):
        pg.gabriel_graph([])
    with pytest.raises(pg.InvalidInputError):
        pg.gabriel_graph(np.zeros((0, 2)))
    with pytest.raises(pg.InvalidInputError):
        pg.gabriel_graph(np.zeros((4, 1)))             # 1D points
    with pytest.raises(pg.InvalidInputError):
        pg.delaunay_graph(np.random.default_rng(0).random((20, 7)))   # up to 6 dimensions
    with pytest.raises(TypeError):
        pg.gabriel_graph(np.zeros((4, 2), dtype=complex))
    with pytest.raises(TypeError):
        pg.gabriel_graph(np.zeros((4, 2), dtype=bool))
    with pytest.raises(TypeError):
        pg.gabriel_graph(np.array([["a", "b"]]))
    assert pg.gabriel_graph([[0, 0]]).shape == (0, 2)  # one point: no edge, as the CLI
    with pytest.raises(pg.InvalidInputError):
        pg.k_nearest_neighbors([[0, 0]], 1)             # fewer points than the graph needs


@pytest.mark.parametrize("call", [
    lambda: pg.beta_skeleton(SQUARE, 0.5),
    lambda: pg.graph("beta", SQUARE),
    lambda: pg.unit_disk_graph(SQUARE, 0),
    lambda: pg.unit_disk_graph(SQUARE, -1),
    lambda: pg.graph("udg", SQUARE),
    lambda: pg.k_nearest_neighbors(SQUARE, 0),
    lambda: pg.k_nearest_neighbors(SQUARE, 5),          # needs more than k distinct points
    lambda: pg.k_nearest_neighbors(SQUARE, 2.5),
    lambda: pg.r_sphere_of_influence_graph(SQUARE, 0),
    lambda: pg.r_sphere_of_influence_graph(SQUARE, 5),
    lambda: pg.r_sphere_of_influence_graph(SQUARE, 1, prune=-1),
    lambda: pg.r_sphere_of_influence_graph(SQUARE, 1, prune=float("nan")),
    lambda: pg.ellipsoidal_sphere_of_influence_graph(SQUARE, 1, axis_ratio=0),
    lambda: pg.ellipsoidal_sphere_of_influence_graph(SQUARE, 1, k_pca=0),
    lambda: pg.gabriel_graph(SQUARE, "half-open"),
    lambda: pg.gabriel_graph(SQUARE, duplicates="ignore"),
    lambda: pg.gabriel_graph(SQUARE, concurrency="gpu"),
    lambda: pg.gabriel_graph(SQUARE, threads=-1),
    lambda: pg.graph("voronoi", SQUARE),
    lambda: pg.k_nearest_neighbor_graph(SQUARE, 2, "both"),
])
def test_bad_parameters(call):
    with pytest.raises(pg.InvalidInputError):
        call()


def test_construction_releases_the_interpreter():
    points = np.random.default_rng(0).random((200000, 3))
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start = time.perf_counter()
    pg.gabriel_graph(points, concurrency="sequential")
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    # with the lock held the other thread could not run at all during the call
    assert len(during) > 10, (len(during), end - start)
