# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The result types of the module (plain dataclasses of numpy arrays)."""

from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np


@dataclass
class Graph:
    """A graph of any kind, as `graph()` returns it.

    edges: (m, 2) int64, i < j, sorted (None for directed neighbour lists);
    lists: (n, k) int64, row i the k sites nearest to point i, nearest first (neighbour lists
    without `symmetry`, else None); duplicate_groups: the groups of coincident points, each
    sorted (only the first member of a group has edges).
    The radius graphs also fill virtual (m,) bool (pruned edges), radii (n,) float64 (radius of
    influence, within one ulp), radius_witness (n,) int64 (a site at exactly that distance) and
    prune_threshold; the ellipsoidal one semi_axes (n, d), axes (n, d, d) (unit rows) and scale (n,).
    library_seconds: the time the library's construction took, without the conversions.
    """

    kind: str
    number_of_points: int
    duplicate_groups: List[List[int]]
    edges: Optional[np.ndarray] = None
    lists: Optional[np.ndarray] = None
    virtual: Optional[np.ndarray] = None
    radii: Optional[np.ndarray] = None
    radius_witness: Optional[np.ndarray] = None
    prune_threshold: Optional[float] = None
    semi_axes: Optional[np.ndarray] = None
    axes: Optional[np.ndarray] = None
    scale: Optional[np.ndarray] = None
    library_seconds: float = 0.0

    @property
    def real_edges(self) -> np.ndarray:
        """The edges that are not virtual (all of them for graphs without pruning)."""
        if self.virtual is None:
            return self.edges
        return self.edges[~self.virtual]


@dataclass
class InfluenceGraph:
    """An (ellipsoidal) r-sphere-of-influence graph: its edges (m, 2), which of them are virtual
    (pruned, at least prune_threshold long), and the radius of influence of every point."""

    edges: np.ndarray
    virtual: np.ndarray
    radii: np.ndarray
    prune_threshold: float
    duplicate_groups: List[List[int]]
    radius_witness: np.ndarray
    semi_axes: Optional[np.ndarray] = None
    axes: Optional[np.ndarray] = None

    @property
    def real_edges(self) -> np.ndarray:
        """The edges that are not virtual."""
        return self.edges[~self.virtual]


@dataclass
class EdgeReport:
    """One difference between a candidate and the true graph, with its certificate.

    verdict: "missing", "extra", "repeated" or "misranked"; reason: "in_graph", "site_inside",
    "site_on_boundary", "not_delaunay", "beyond_radii", "beyond_radius", "virtual_edge",
    "not_nearest", "duplicate_point", "in_no_minimum_tree", "heavier_edge" or "closes_cycle"
    (the manual's section "Verifying Other Implementations" explains each certificate).
    """

    verdict: str
    reason: str
    i: int
    j: int
    witnesses: List[int] = field(default_factory=list)
    weights: List[str] = field(default_factory=list)
    segment_parameter: str = ""
    values: List[str] = field(default_factory=list)
    length: float = float("nan")
    radius_i: float = float("nan")
    radius_j: float = float("nan")
    rank: int = 0
    true_rank: int = 0
    reverse_rank: int = 0


@dataclass
class Verification:
    """What `verify_graph()` found: whether the candidate is the true graph, the counts, and one
    report per difference, sorted by (i, j)."""

    equal: bool
    candidate_edges: int
    true_edges: int
    missing: int
    extra: int
    repeated: int
    misranked: int
    components: int
    reports: List[EdgeReport]

    def __bool__(self):
        return self.equal


@dataclass
class TrainingSelection:
    """Which samples editing or cleaning keeps, and why the others go.

    kept: (k,) int64 ascending; removed: (r,) int64 ascending, with per removed sample reason
    ("neighbors_share_class", "outvoted_by_neighbors" or "misclassified_by_nearest"), round,
    neighbors, winning_label and winning_votes; rounds: the rounds that ran."""

    kept: np.ndarray
    removed: np.ndarray
    reason: List[str]
    round: np.ndarray
    neighbors: np.ndarray
    winning_label: np.ndarray
    winning_votes: np.ndarray
    rounds: int


@dataclass
class SurfaceEvaluation:
    """The surface's function and its ingredients at m locations: value (f̂, NaN where undefined),
    raw_value (f), average (m, 3), normal (m, 3), bandwidth, sampling_radius, nearest_distance,
    support (points with a positive weight), fit ("plane", "line" or "point") and inside."""

    value: np.ndarray
    raw_value: np.ndarray
    average: np.ndarray
    normal: np.ndarray
    bandwidth: np.ndarray
    sampling_radius: np.ndarray
    nearest_distance: np.ndarray
    support: np.ndarray
    fit: List[str]
    inside: np.ndarray


@dataclass
class SurfaceProjection:
    """The projections of m queries: points (m, 3), NaN rows where it failed; status per query
    ("converged", "outside-domain", "no-support", "outside-boundary", "no-convergence");
    evaluations of f per query."""

    points: np.ndarray
    status: List[str]
    evaluations: np.ndarray
