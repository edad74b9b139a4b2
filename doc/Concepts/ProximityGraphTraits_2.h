/*!
\ingroup PkgProximityGraphsConcepts
\cgalConcept

The requirements on the traits class of the 2D graph constructions of this package
(`geom_traits` named parameter). The traits object is also the geometric traits of the
`CGAL::Delaunay_triangulation_2` built from the sites, hence the refinement below. Besides it, the
constructions use only the predicates listed here; none of them uses a construction, so that a
kernel with exact predicates gives exact graphs.

\cgalRefines `DelaunayTriangulationTraits_2`

\cgalHasModel `CGAL::Proximity_graphs::Proximity_graph_traits_2<K>`, for any \cgal kernel `K`

In addition `Point_2` must provide `cartesian(int)` (true of every \cgal kernel point), and the
coordinates and `FT` must be number types that `CGAL::to_interval()` and `CGAL::is_finite()`
accept: the sites are checked for non-finite coordinates and the range search bounds them by
intervals.

\sa `ProximityGraphTraits_3`
*/
class ProximityGraphTraits_2
{
public:

/// \name Types
/// @{

/// the number type; the type of \f$ \beta \f$
typedef unspecified_type FT;

/// the point type
typedef unspecified_type Point_2;

/// @}

/// \name Predicates
/// @{

/*!
a predicate object that must provide
`CGAL::Bounded_side operator()(const Point_2& p, const Point_2& q, const Point_2& v, const FT& beta)`,
which returns the position of `v` relative to the lune of the \f$ \beta \f$-skeleton of `p` and `q`,
\f$ \beta \ge 1 \f$: `CGAL::ON_BOUNDED_SIDE` when \f$ \beta\,(v-p)\cdot(q-p) > |pv|^2 \f$ and
\f$ \beta\,(v-q)\cdot(p-q) > |qv|^2 \f$, `CGAL::ON_UNBOUNDED_SIDE` when one of the two inequalities
fails strictly (the left-hand side is smaller), `CGAL::ON_BOUNDARY` otherwise.
Used by `beta_skeleton()` and `relative_neighborhood_graph()` (\f$ \beta = 2 \f$) and by the
candidate filter of `euclidean_minimum_spanning_tree()`.
Model: `CGAL::Proximity_graphs::Functors::Side_of_beta_lune_2`.
*/
typedef unspecified_type Side_of_beta_lune_2;

/*!
a predicate object that must provide
`CGAL::Bounded_side operator()(const Point_2& p, const Point_2& q, const Point_2& t)`,
the position of `t` relative to the circle of diameter `pq` (the diametral circle of the Gabriel
test). Used by `gabriel_graph()` and by the candidate filter of the other lune graphs.
*/
typedef unspecified_type Side_of_bounded_circle_2;

/*!
a predicate object that must provide
`CGAL::Comparison_result operator()(const Point_2& p, const Point_2& q, const Point_2& r, const Point_2& s)`,
which compares the distance from `p` to `q` with the distance from `r` to `s`. It orders the
candidate edges of the minimum spanning tree by exact length.
*/
typedef unspecified_type Compare_distance_2;

/*!
a predicate object that must provide
`CGAL::Oriented_side operator()(const Point_2& p, const Point_2& q, const Point_2& r, const Point_2& s)`,
the side of `s` relative to the circle through `p`, `q`, `r`. The constructions use it to find
the groups of co-circular triangulation faces that form one cell of the Delaunay subdivision.
Required by `DelaunayTriangulationTraits_2` already.
*/
typedef unspecified_type Side_of_oriented_circle_2;



/// @}

/// \name Access to the Predicate Objects
/// @{

/// returns a `Side_of_beta_lune_2` object
Side_of_beta_lune_2 side_of_beta_lune_2_object() const;

/// returns a `Side_of_bounded_circle_2` object
Side_of_bounded_circle_2 side_of_bounded_circle_2_object() const;

/// returns a `Compare_distance_2` object
Compare_distance_2 compare_distance_2_object() const;

/// returns a `Side_of_oriented_circle_2` object
Side_of_oriented_circle_2 side_of_oriented_circle_2_object() const;



/// @}

};
