# Copyright (c) 2026 The Proximity_graphs project.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Proximity graphs of point sets with exact predicates, and what they are used for.

The functions of this module call the C++ library Proximity_graphs (the algorithms of the
``proximity_graph`` program, with the same parameters and defaults): every combinatorial decision
is exact on the input coordinates.

Points are an (n, d) array or a sequence of n rows of d numbers. Doubles are taken as they are;
integers beyond 2**53, ``fractions.Fraction``, ``decimal.Decimal`` and strings such as "1/3" or
"0.1" make the call exact (the coordinates as rationals, the CLI's --exact-input). Nothing is
rounded on the way in.

Graphs: delaunay_graph, delaunay_triangulation_edges, gabriel_graph, relative_neighborhood_graph,
beta_skeleton, euclidean_minimum_spanning_tree, sphere_of_influence_graph,
r_sphere_of_influence_graph, ellipsoidal_sphere_of_influence_graph, unit_disk_graph,
k_nearest_neighbors, nearest_centroid_neighbors, k_nearest_neighbor_graph, and graph() for any of
them by its CLI name. Checking: verify_graph. Training sets: edit, clean, classify. Surfaces:
PointSetSurface.

Every call releases the interpreter lock. concurrency="parallel" (the default, as the CLI) runs
the library's parallel code (CGAL's Parallel_tag) on at most `threads` threads (0: all cores);
"sequential" or threads=1 the sequential code. The result is the same either way.

Bad input raises InvalidInputError (a ValueError) with the library's message and the row it is
about; arrays of the wrong type raise TypeError.
"""

from . import _core
from . import _arguments as _a
from ._arguments import InvalidInputError
from ._results import (EdgeReport, Graph, InfluenceGraph, SurfaceEvaluation, SurfaceProjection, TrainingSelection,
                       Verification)

__all__ = [
    "InvalidInputError", "Graph", "InfluenceGraph", "Verification", "EdgeReport", "TrainingSelection",
    "SurfaceEvaluation", "SurfaceProjection", "PointSetSurface",
    "graph", "graph_kinds", "delaunay_graph", "delaunay_triangulation_edges", "gabriel_graph",
    "relative_neighborhood_graph", "beta_skeleton", "euclidean_minimum_spanning_tree", "sphere_of_influence_graph",
    "r_sphere_of_influence_graph", "ellipsoidal_sphere_of_influence_graph", "unit_disk_graph",
    "k_nearest_neighbors", "nearest_centroid_neighbors", "k_nearest_neighbor_graph", "verify_graph",
    "edit", "clean", "classify",
]

__version__ = "0.1.0"

_KINDS = {k["name"]: k for k in _core.graph_kinds()}
for _k in list(_KINDS.values()):
    if _k["alias"]:
        _KINDS[_k["alias"]] = _k


def graph_kinds():
    """The graphs by their CLI names: name -> {"title", "description", "min_dimension",
    "max_dimension" (0: any)}; the same table as ``proximity_graph --help``."""
    return {name: dict(k) for name, k in _KINDS.items()}


_PARAMETERS = {
    "points": "points : (n, d) array or sequence of rows\n"
              "    The points (see the module's help for exact input).",
    "neighborhood": 'neighborhood : "open" or "closed", default "open"\n'
                    "    closed: a point on the boundary of the ball or lune of pq also removes the edge pq.",
    "beta": "beta : number >= 1\n"
            "    beta of the lune-based beta-skeleton (exact when the points are).",
    "r": "r : int >= 1, default {r}\n"
         "    The rank of the neighbour that defines the radii of influence; needs more than r distinct points.",
    "prune": "prune : float >= 0 or None, default None\n"
             "    Mark the edges at least Q3 + prune*IQR long as virtual (Q3, IQR: quartiles of all edge lengths).",
    "strict": "strict : bool, default False\n"
              "    An edge needs a distance strictly below the bound (default: equal distances give edges).",
    "k_pca": "k_pca : int >= 1, default 8\n"
             "    The neighbours whose covariance orients each ellipsoid.",
    "axis_ratio": "axis_ratio : float in (0, 1], default 0.25\n"
                  "    No semi-axis is shorter than axis_ratio times the longest.",
    "radius": "radius : number > 0\n"
              "    The radius R of the unit disk graph (exact when the points are).",
    "k": "k : int >= 1\n"
         "    The number of neighbours; needs more than k distinct points.",
    "symmetry": 'symmetry : "symmetric" or "mutual"\n'
                "    symmetric: pq if either is among the k nearest of the other; mutual: if both are.",
    "duplicates": 'duplicates : "merge" or "error", default "merge"\n'
                  "    merge: coincident points are one site, represented by the lowest index; error: they raise.",
    "concurrency": 'concurrency : "parallel" or "sequential", default "parallel"; threads : int >= 0, default 0\n'
                   "    The parallel code on at most `threads` threads (0: all cores); the result is the same.",
}


def _doc(kind, parameters, returns, r_default=1):
    info = _KINDS[kind]
    lines = [f"{info['title']} (proximity_graph {kind}).", ""]
    lines += ["    " + line for line in info["description"].splitlines()]
    lines += ["", "Parameters", "----------"]
    for p in ["points"] + parameters + ["duplicates", "concurrency"]:
        lines.append(_PARAMETERS[p].format(r=r_default))
    lines += ["", "Returns", "-------", returns]
    return "\n".join(lines)


_EDGES = "(m, 2) int64 array: the edges i < j, sorted ascending."


def _request(kind, **options):
    request = {
        "kind": kind, "neighborhood": "open", "beta": 1.0, "beta_exact": "1", "r": 1, "prune": None,
        "strict": False, "radius": 0.0, "radius_exact": "0", "k": 0, "symmetry": "", "k_pca": 8,
        "axis_ratio": 0.25, "duplicates": "merge", "parallel": True,
    }
    request.update(options)
    return request


def _graph_options(kind, neighborhood="open", beta=None, r=None, prune=None, strict=False, radius=None, k=None,
                   symmetry=None, k_pca=8, axis_ratio=0.25, duplicates="merge"):
    """Checks the parameters of graph `kind` as the CLI does; returns make_graph()'s request."""
    if kind not in _KINDS:
        raise InvalidInputError(f"unknown graph {kind!r} (choose one of {', '.join(sorted(_KINDS))})")
    info = _KINDS[kind]
    name = info["name"]
    o = {"kind": name, "duplicates": _a.choice(duplicates, "duplicates", ("merge", "error"))}
    o["neighborhood"] = _a.choice(neighborhood, "neighborhood", ("open", "closed"))
    if name == "beta":
        if beta is None:
            raise InvalidInputError("the beta-skeleton needs beta (a number >= 1)")
        o["beta"], o["beta_exact"] = _a.real(beta, "beta", at_least=1)
    if name in ("sig", "esig"):
        default_r = 3 if name == "esig" else 1
        o["r"] = _a.count(default_r if r is None else r, "r")
        if kind == "sig" and o["r"] != 1:
            raise InvalidInputError("the sphere-of-influence graph has r = 1 (use r_sphere_of_influence_graph)")
        if prune is not None:
            o["prune"] = _a.factor(prune, "prune", low=0)
    o["strict"] = bool(strict)
    if name == "esig":
        o["k_pca"] = _a.count(k_pca, "k_pca")
        o["axis_ratio"] = _a.factor(axis_ratio, "axis_ratio", low=0, high=1, low_open=True)
    if name == "udg":
        if radius is None:
            raise InvalidInputError("the unit disk graph needs radius (a number > 0)")
        o["radius"], o["radius_exact"] = _a.real(radius, "radius", positive=True)
    if name in ("knn", "ncn"):
        if k is None:
            raise InvalidInputError(f"the {info['title']} needs k (an integer >= 1)")
        o["k"] = _a.count(k, "k")
        if symmetry is not None:
            o["symmetry"] = _a.choice(symmetry, "symmetry", ("symmetric", "mutual"))
    return _request(**o)


def _dimensions(kind):
    info = _KINDS[kind]
    return (info["min_dimension"], info["max_dimension"] or None)


def _points_args(p):
    return (p.array, p.exact, p.n, p.d)


def _build(kind, points, concurrency, threads, **options):
    request = _graph_options(kind, **options)
    parallel, threads = _a.concurrency(concurrency, threads)
    request["parallel"] = parallel
    p = _a.points(points, dimensions=_dimensions(kind))
    return _a.call(_core.graph, *_points_args(p), request, threads)


def graph(kind, points, *, neighborhood="open", beta=None, r=None, prune=None, strict=False, radius=None, k=None,
          symmetry=None, k_pca=8, axis_ratio=0.25, duplicates="merge", concurrency="parallel", threads=0):
    """The graph `kind` (a name of ``proximity_graph --help``: "delaunay", "delaunay-triangulation",
    "gabriel", "rng", "beta", "mst", "sig", "rsig", "esig", "udg", "knn", "ncn") with the parameters
    that apply to it, as a `Graph` with everything the library returns (duplicate groups, radii,
    virtual edges, ellipsoids). The named functions below return the same as arrays."""
    g = _build(kind, points, concurrency, threads, neighborhood=neighborhood, beta=beta, r=r, prune=prune,
               strict=strict, radius=radius, k=k, symmetry=symmetry, k_pca=k_pca, axis_ratio=axis_ratio,
               duplicates=duplicates)
    return Graph(kind=_KINDS[kind]["name"], number_of_points=g["number_of_points"],
                 duplicate_groups=g["duplicate_groups"], edges=g.get("edges"), lists=g.get("lists"),
                 virtual=g.get("virtual"), radii=g.get("radii"), radius_witness=g.get("radius_witness"),
                 prune_threshold=g.get("prune_threshold"), semi_axes=g.get("semi_axes"), axes=g.get("axes"),
                 scale=g.get("scale"), library_seconds=g["library_seconds"])


def delaunay_graph(points, *, duplicates="merge", concurrency="parallel", threads=0):
    return _build("delaunay", points, concurrency, threads, duplicates=duplicates)["edges"]


def delaunay_triangulation_edges(points, *, duplicates="merge", concurrency="parallel", threads=0):
    return _build("delaunay-triangulation", points, concurrency, threads, duplicates=duplicates)["edges"]


def gabriel_graph(points, neighborhood="open", *, duplicates="merge", concurrency="parallel", threads=0):
    return _build("gabriel", points, concurrency, threads, neighborhood=neighborhood, duplicates=duplicates)["edges"]


def relative_neighborhood_graph(points, neighborhood="open", *, duplicates="merge", concurrency="parallel", threads=0):
    return _build("rng", points, concurrency, threads, neighborhood=neighborhood, duplicates=duplicates)["edges"]


def beta_skeleton(points, beta, neighborhood="open", *, duplicates="merge", concurrency="parallel", threads=0):
    return _build("beta", points, concurrency, threads, beta=beta, neighborhood=neighborhood,
                  duplicates=duplicates)["edges"]


def euclidean_minimum_spanning_tree(points, *, duplicates="merge", concurrency="parallel", threads=0):
    return _build("mst", points, concurrency, threads, duplicates=duplicates)["edges"]


def _influence(g):
    return InfluenceGraph(edges=g["edges"], virtual=g["virtual"], radii=g["radii"],
                          prune_threshold=g["prune_threshold"], duplicate_groups=g["duplicate_groups"],
                          radius_witness=g["radius_witness"], semi_axes=g.get("semi_axes"), axes=g.get("axes"))


def sphere_of_influence_graph(points, prune=None, strict=False, *, duplicates="merge", concurrency="parallel",
                              threads=0):
    return _influence(_build("sig", points, concurrency, threads, r=1, prune=prune, strict=strict,
                             duplicates=duplicates))


def r_sphere_of_influence_graph(points, r=1, prune=None, strict=False, *, duplicates="merge",
                                concurrency="parallel", threads=0):
    return _influence(_build("rsig", points, concurrency, threads, r=r, prune=prune, strict=strict,
                             duplicates=duplicates))


def ellipsoidal_sphere_of_influence_graph(points, r=3, prune=None, strict=False, k_pca=8, axis_ratio=0.25, *,
                                          duplicates="merge", concurrency="parallel", threads=0):
    return _influence(_build("esig", points, concurrency, threads, r=r, prune=prune, strict=strict, k_pca=k_pca,
                             axis_ratio=axis_ratio, duplicates=duplicates))


def unit_disk_graph(points, radius, strict=False, *, duplicates="merge", concurrency="parallel", threads=0):
    return _build("udg", points, concurrency, threads, radius=radius, strict=strict, duplicates=duplicates)["edges"]


def k_nearest_neighbors(points, k, *, duplicates="merge", concurrency="parallel", threads=0):
    return _build("knn", points, concurrency, threads, k=k, duplicates=duplicates)["lists"]


def nearest_centroid_neighbors(points, k, *, duplicates="merge", concurrency="parallel", threads=0):
    return _build("ncn", points, concurrency, threads, k=k, duplicates=duplicates)["lists"]


def k_nearest_neighbor_graph(points, k, symmetry="symmetric", *, centroid=False, duplicates="merge",
                             concurrency="parallel", threads=0):
    return _build("ncn" if centroid else "knn", points, concurrency, threads, k=k, symmetry=symmetry,
                  duplicates=duplicates)["edges"]


_INFLUENCE = ("InfluenceGraph: edges (m, 2) int64, virtual (m,) bool, radii (n,) float64, prune_threshold, "
              "duplicate_groups, radius_witness")
delaunay_graph.__doc__ = _doc("delaunay", [], _EDGES)
delaunay_triangulation_edges.__doc__ = _doc("delaunay-triangulation", [], _EDGES)
gabriel_graph.__doc__ = _doc("gabriel", ["neighborhood"], _EDGES)
relative_neighborhood_graph.__doc__ = _doc("rng", ["neighborhood"], _EDGES)
beta_skeleton.__doc__ = _doc("beta", ["beta", "neighborhood"], _EDGES)
euclidean_minimum_spanning_tree.__doc__ = _doc("mst", [], _EDGES)
sphere_of_influence_graph.__doc__ = _doc("sig", ["prune", "strict"], _INFLUENCE)
r_sphere_of_influence_graph.__doc__ = _doc("rsig", ["r", "prune", "strict"], _INFLUENCE)
ellipsoidal_sphere_of_influence_graph.__doc__ = _doc(
    "esig", ["r", "prune", "strict", "k_pca", "axis_ratio"],
    _INFLUENCE + ", semi_axes (n, d) ascending, axes (n, d, d) unit rows", r_default=3)
unit_disk_graph.__doc__ = _doc("udg", ["radius", "strict"], _EDGES)
k_nearest_neighbors.__doc__ = _doc("knn", ["k"], "(n, k) int64 array: row i the k nearest other sites of point i, "
                                                 "nearest first, equal distances by index.")
nearest_centroid_neighbors.__doc__ = _doc("ncn", ["k"], "(n, k) int64 array: row i the k sites chosen for point i, "
                                                        "in the order chosen.")
k_nearest_neighbor_graph.__doc__ = _doc("knn", ["k", "symmetry"], _EDGES + " (centroid=True: of the nearest "
                                                                          "centroid neighbours)")


def verify_graph(kind, points, edges, *, neighborhood="open", beta=None, r=None, prune=None, strict=False,
                 radius=None, k=None, symmetry=None, k_pca=8, axis_ratio=0.25, duplicates="merge",
                 concurrency="parallel", threads=0):
    """Compares `edges`, the graph `kind` on `points` computed elsewhere, with the true graph
    (proximity_graph verify).

    `edges` is an (m, 2) integer array in any order and orientation; for the neighbour lists
    ("knn", "ncn" without `symmetry`) the directed pairs (i, j) of each list in its order. The
    parameters are those of `graph()`. Returns a `Verification`: `equal`, the counts, and one
    `EdgeReport` per missing, extra, repeated or misranked edge with its certificate (a witness
    site inside the ball or lune, the radii exceeded, lifted Delaunay weights, ranks ...). For
    "delaunay-triangulation" an edge it leaves out is reported only if it is in every Delaunay
    triangulation; for "mst" any minimum spanning tree is accepted (ties).
    """
    request = _graph_options(kind, neighborhood=neighborhood, beta=beta, r=r, prune=prune, strict=strict,
                             radius=radius, k=k, symmetry=symmetry, k_pca=k_pca, axis_ratio=axis_ratio,
                             duplicates=duplicates)
    parallel, threads = _a.concurrency(concurrency, threads)
    request["parallel"] = parallel
    p = _a.points(points, dimensions=_dimensions(kind))
    candidate = _a.edges(edges, p.n)
    v = _a.call(_core.verify, *_points_args(p), request, candidate, threads)
    s = v["summary"]
    return Verification(equal=s["equal"], candidate_edges=s["candidate_edges"], true_edges=s["true_edges"],
                        missing=s["missing"], extra=s["extra"], repeated=s["repeated"], misranked=s["misranked"],
                        components=s["components"], reports=[EdgeReport(**r) for r in v["reports"]])


_REASONS = {0: "neighbors_share_class", 1: "outvoted_by_neighbors", 2: "misclassified_by_nearest"}
_TRAINING_GRAPHS = {"edit": ("delaunay", "gabriel", "rng", "wilson"),
                    "clean": ("delaunay", "gabriel", "rng", "sig", "knn", "ncn")}


def _selection(rule, points, labels, graph, neighborhood, k, r, fraction, rounds, concurrency, threads):
    p = _a.points(points, "training points", exact_allowed=False)
    classes, names = _a.labels(labels, p.n)
    parallel, threads = _a.concurrency(concurrency, threads)
    _a.choice(graph, "graph", _TRAINING_GRAPHS[rule])
    o = {"graph": graph, "neighborhood": _a.choice(neighborhood, "neighborhood", ("open", "closed")),
         "k": _a.count(k, "k"), "r": _a.count(r, "r"),
         "fraction": _a.real(fraction, "fraction", at_least=0, at_most=1)[1],
         "rounds": 0 if rounds == "all" else _a.count(rounds, "rounds")}
    s = _a.call(_core.select_training_set, p.array, classes, "wilson" if graph == "wilson" else rule, o, parallel,
                threads)
    return TrainingSelection(kept=s["kept"], removed=s["removed"], reason=[_REASONS[c] for c in s["reason"].tolist()],
                             round=s["round"], neighbors=s["neighbors"], winning_label=names[s["winning_class"]],
                             winning_votes=s["winning_votes"], rounds=s["rounds"])


def edit(points, labels, graph="gabriel", *, neighborhood="open", k=3, concurrency="parallel", threads=0):
    """Edits (condenses) a training set (proximity_graph edit): a sample goes when every graph
    neighbour has its label. graph: "delaunay" (keeps the 1-NN decision), "gabriel", "rng", or
    "wilson" (Wilson's editing: a sample goes when its k nearest others vote another label).
    neighborhood applies to gabriel and rng; k (default 3) to wilson. Labels: any one-dimensional
    array of comparable values, one per point (ties go to the label first in sorted order).
    Returns a `TrainingSelection`."""
    return _selection("edit", points, labels, graph, neighborhood, k, 1, 0, 1, concurrency, threads)


def clean(points, labels, graph="gabriel", *, neighborhood="open", k=3, r=1, fraction=0, rounds=1,
          concurrency="parallel", threads=0):
    """Cleans a training set (proximity_graph clean): a sample goes when the label winning among its
    graph neighbours is another one and holds at least `fraction` of them (exact, 0 to 1).
    graph: "delaunay", "gabriel", "rng", "sig" (r-SIG with r), "knn" or "ncn" (k neighbours,
    default 3). rounds: repeat on the samples left at most that many times (default 1), or "all".
    Returns a `TrainingSelection`."""
    return _selection("clean", points, labels, graph, neighborhood, k, r, fraction, rounds, concurrency, threads)


def classify(train_points, train_labels, queries, k=1, *, concurrency="parallel", threads=0):
    """The k-NN label of each query (proximity_graph classify): the label most frequent among its
    k nearest training samples (exact distances); a tie goes to the label of the nearest sample
    among the tied ones. Returns an array of the training labels' type."""
    t = _a.points(train_points, "training points", exact_allowed=False)
    q = _a.points(queries, "queries", exact_allowed=False)
    if q.d != t.d:
        raise InvalidInputError(f"the queries have {q.d} coordinates, the training points {t.d}")
    classes, names = _a.labels(train_labels, t.n)
    k = _a.count(k, "k")
    if k > t.n:
        raise InvalidInputError(f"k = {k} exceeds the {t.n} training samples")
    parallel, threads = _a.concurrency(concurrency, threads)
    c = _a.call(_core.classify, t.array, classes, q.array, k, parallel, threads)
    return names[c]


def _rows_of_three(values, what):
    p = _a.points(values, what, dimensions=(3, 3), exact_allowed=False)
    return p.array


class PointSetSurface:
    """The surface of a 3D point cloud (proximity_graph evaluate / project / intersect): the zero set
    of f(x) = n(x).(a(x) - x), with weighted averages a(x) and normals n(x) over the cloud's
    r-sphere-of-influence graph.

    Parameters (the CLI's surface options, same defaults): points (n, 3); normals (n, 3) oriented
    normals or None (then oriented by propagation); kernel "gaussian" | "cubic" | "tricube" |
    "wendland"; distance "geodesic" | "euclidean"; graph "rsig" | "esig"; r (3); eta (3), the
    scale of the automatic bandwidth; bandwidth (None: automatic); boundary (True): boundary
    detection; orient_normals (True); theta_epsilon (1e-4). concurrency and threads as for the
    graphs, for the construction and for every query batch (the result does not depend on them).
    """

    def __init__(self, points, normals=None, *, kernel="gaussian", distance="geodesic", graph="rsig", r=3, eta=3.0,
                 bandwidth=None, boundary=True, orient_normals=True, theta_epsilon=1e-4, concurrency="parallel",
                 threads=0):
        cloud = _rows_of_three(points, "the cloud")
        n = None
        if normals is not None:
            n = _rows_of_three(normals, "the normals")
            if n.shape[0] != cloud.shape[0]:
                raise InvalidInputError(f"{n.shape[0]} normals for {cloud.shape[0]} points")
        self._parallel, self._threads = _a.concurrency(concurrency, threads)
        o = {"kernel": _a.choice(kernel, "kernel", ("gaussian", "cubic", "tricube", "wendland")),
             "distance": _a.choice(distance, "distance", ("geodesic", "euclidean")),
             "graph": _a.choice(graph, "graph", ("rsig", "esig")), "r": _a.count(r, "r"),
             "eta": _a.factor(eta, "eta", low=0, low_open=True),
             "bandwidth": 0.0 if bandwidth is None else _a.factor(bandwidth, "bandwidth", low=0, low_open=True),
             "detect_boundary": bool(boundary), "orient_normals": bool(orient_normals),
             "theta_epsilon": _a.factor(theta_epsilon, "theta_epsilon", low=0, high=1, low_open=True)}
        self._surface = _a.call(_core.Surface, cloud, n, o, self._threads)

    def __len__(self):
        return self._surface.size()

    @property
    def has_oriented_normals(self):
        """Whether the sign of n(x) follows oriented normals (propagated or given)."""
        return self._surface.has_oriented_normals()

    @property
    def bbox(self):
        """The cloud's bounding box (xmin, ymin, zmin, xmax, ymax, zmax)."""
        return tuple(self._surface.bbox())

    @property
    def sampled_area(self):
        """The area the cloud samples (sum over its points of pi rho^2 / r)."""
        return self._surface.sampled_area()

    def sampling_radius(self):
        """Per cloud point: its longest graph edge divided by r (0 if isolated)."""
        return self._surface.sampling_radius()

    def spacing(self):
        """Per cloud point: the mean length of its graph edges (0 if isolated)."""
        return self._surface.spacing()

    def isolated(self):
        """Per cloud point: whether it has no graph edge that the surface uses."""
        return self._surface.isolated()

    def evaluate(self, x):
        """f and its ingredients at the locations x (m, 3): a `SurfaceEvaluation`."""
        e = _a.call(self._surface.evaluate, _rows_of_three(x, "the queries"), self._parallel, self._threads)
        return SurfaceEvaluation(**e)

    def __call__(self, x):
        """f̂ at the locations x (m, 3): an (m,) array, NaN where f is not defined."""
        return self.evaluate(x).value

    def project(self, x, max_iterations=50, tolerance=1e-6):
        """Projects the queries x (m, 3) onto the surface: a `SurfaceProjection` (NaN rows where it
        failed, with the status of each query)."""
        q = _rows_of_three(x, "the queries")
        iterations = _a.count(max_iterations, "max_iterations")
        tol = _a.factor(tolerance, "tolerance", low=0, low_open=True)
        p = _a.call(self._surface.project, q, iterations, tol, self._parallel, self._threads)
        return SurfaceProjection(**p)

    def intersect(self, sources, directions, tolerance=1e-6):
        """The first crossing of each ray (sources (m, 3), directions (m, 3), any nonzero length)
        with the surface: (m, 3), NaN rows where the ray does not hit it."""
        s = _rows_of_three(sources, "the ray sources")
        d = _rows_of_three(directions, "the ray directions")
        if d.shape[0] != s.shape[0]:
            raise InvalidInputError(f"{d.shape[0]} directions for {s.shape[0]} sources")
        tol = _a.factor(tolerance, "tolerance", low=0, low_open=True)
        return _a.call(self._surface.intersect, s, d, tol, self._parallel, self._threads)
