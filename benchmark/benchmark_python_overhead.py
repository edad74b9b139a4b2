#!/usr/bin/env python3
# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Cost of the Python module around the library: a graph built from a numpy array, the whole call
(argument checks, conversion to CGAL points, the construction, the result as numpy arrays)
against the library's construction alone, timed inside the same call. One line per run and one
summary line per graph and mode, `key=value` fields separated by spaces:

  dataset=uniform3 n=1000000 graph=gabriel concurrency=sequential python_s=... library_s=... ratio=...

Usage: PYTHONPATH=build/python /usr/bin/python3 benchmark/benchmark_python_overhead.py [--n N]
       [--runs R] [--graph NAME]... [--concurrency sequential|parallel]...
"""

import argparse
import statistics
import time

import numpy as np

import proximity_graphs as pg


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--n", type=int, default=1_000_000)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--graph", action="append")
    parser.add_argument("--concurrency", action="append")
    a = parser.parse_args()
    points = np.random.default_rng(20261224).random((a.n, 3))
    for graph in a.graph or ["gabriel"]:
        options = {"r": 3} if graph == "rsig" else {}
        for mode in a.concurrency or ["sequential", "parallel"]:
            ratios, totals, inside = [], [], []
            for run in range(a.runs):
                start = time.perf_counter()
                g = pg.graph(graph, points, concurrency=mode, **options)
                total = time.perf_counter() - start
                ratios.append(total / g.library_seconds)
                totals.append(total)
                inside.append(g.library_seconds)
                print(f"dataset=uniform3 n={a.n} graph={graph} concurrency={mode} run={run} python_s={total:.4f} "
                      f"library_s={g.library_seconds:.4f} ratio={total / g.library_seconds:.4f} "
                      f"edges={len(g.edges)}", flush=True)
            print(f"dataset=uniform3 n={a.n} graph={graph} concurrency={mode} runs={a.runs} "
                  f"python_s={statistics.median(totals):.4f} library_s={statistics.median(inside):.4f} "
                  f"ratio={statistics.median(ratios):.4f} ratio_min={min(ratios):.4f} ratio_max={max(ratios):.4f}",
                  flush=True)


if __name__ == "__main__":
    main()
