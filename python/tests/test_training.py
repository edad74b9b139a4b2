# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""edit, clean and classify give the command-line program's rows and labels."""

import os
import tempfile

import numpy as np
import pytest

import proximity_graphs as pg
from conftest import data_dir, run_cli


def table(name):
    path = os.path.join(data_dir(), "classification", name)
    raw = np.genfromtxt(path, delimiter=",", dtype=str, skip_header=1)
    return path, raw[:, :-1].astype(float), raw[:, -1]


def cli_rows(stdout):
    return np.array([int(x) for x in stdout.split()], dtype=np.int64)


@pytest.mark.parametrize("data", ["two_moons_2d.csv", "iris.csv", "wine.csv"])
@pytest.mark.parametrize("graph", ["delaunay", "gabriel", "rng", "wilson"])
def test_edit_equals_cli(data, graph):
    path, x, y = table(data)
    if graph == "delaunay" and x.shape[1] > 6:
        pytest.skip("the Delaunay graph takes up to 6 dimensions")
    ours = pg.edit(x, y, graph)
    theirs = cli_rows(run_cli(["edit", "--graph", graph, "-q", path]))
    np.testing.assert_array_equal(ours.kept, theirs)
    assert len(ours.kept) + len(ours.removed) == len(x)
    assert set(ours.reason) <= {"neighbors_share_class", "misclassified_by_nearest"}


@pytest.mark.parametrize("data", ["two_moons_2d.csv", "iris.csv"])
@pytest.mark.parametrize("graph,args,params", [
    ("gabriel", [], {}),
    ("rng", ["--closed"], {"neighborhood": "closed"}),
    ("sig", ["--r", "2"], {"r": 2}),
    ("knn", ["--k", "5", "--fraction", "3/5"], {"k": 5, "fraction": "3/5"}),
    ("ncn", ["--rounds", "all"], {"rounds": "all"}),
    ("delaunay", ["--rounds", "3"], {"rounds": 3}),
])
def test_clean_equals_cli(data, graph, args, params):
    path, x, y = table(data)
    ours = pg.clean(x, y, graph, **params)
    theirs = cli_rows(run_cli(["clean", "--graph", graph] + args + ["-q", path]))
    np.testing.assert_array_equal(ours.kept, theirs)
    assert ours.rounds >= 1
    for label in ours.winning_label:
        assert label in set(y)


@pytest.mark.parametrize("k", [1, 3, 8])
def test_classify_equals_cli(k):
    path, x, y = table("two_moons_2d.csv")
    train, query = np.arange(0, len(x), 2), np.arange(1, len(x), 2)
    with tempfile.TemporaryDirectory() as tmp:
        header = "x,y,class\n"
        for name, rows in (("train.csv", train), ("query.csv", query)):
            with open(os.path.join(tmp, name), "w") as f:
                f.write(header + "".join(f"{x[i, 0]!r},{x[i, 1]!r},{y[i]}\n" for i in rows))
        theirs = run_cli(["classify", "--k", str(k), "-q", os.path.join(tmp, "train.csv"),
                          os.path.join(tmp, "query.csv")]).split()
    ours = pg.classify(x[train], y[train], x[query], k)
    assert ours.dtype == y.dtype
    assert list(ours) == theirs
    # numbers as labels come back as numbers
    numeric = pg.classify(x[train], (y[train] == "upper").astype(np.int32) * 7, x[query], k)
    assert numeric.dtype == np.int32 and set(numeric.tolist()) <= {0, 7}
    np.testing.assert_array_equal(numeric == 7, ours == "upper")


def test_training_errors():
    _, x, y = table("two_moons_2d.csv")
    with pytest.raises(pg.InvalidInputError):
        pg.edit(x, y[:-1])
    with pytest.raises(pg.InvalidInputError):
        pg.edit(x, np.zeros(len(x)))              # one class
    with pytest.raises(pg.InvalidInputError):
        pg.edit(x, y, "sig")                      # not an editing graph
    with pytest.raises(pg.InvalidInputError):
        pg.clean(x, y, fraction=2)
    with pytest.raises(pg.InvalidInputError):
        pg.classify(x, y, x[:, :1])
    with pytest.raises(pg.InvalidInputError):
        pg.classify(x, y, x, k=len(x) + 1)
    with pytest.raises(pg.InvalidInputError):
        pg.edit(x, y, "wilson", k=len(x))
    bad = x.copy()
    bad[17, 1] = np.nan
    with pytest.raises(pg.InvalidInputError) as e:
        pg.clean(bad, y)
    assert e.value.row == 17
