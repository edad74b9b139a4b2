/*!
\ingroup PkgProximityGraphsConcepts
\cgalConcept

The requirements on the traits class of the 3D graph constructions of this package
(`geom_traits` named parameter). The traits object is also the geometric traits of the
`CGAL::Delaunay_triangulation_3` built from the sites, hence the refinement below. Besides it, the
constructions use only the predicates listed here; none of them uses a construction, so that a
kernel with exact predicates gives exact graphs.

\cgalRefines `DelaunayTriangulationTraits_3`

\cgalHasModel `CGAL::Proximity_graphs::Proximity_graph_traits_3<K>`, for any \cgal kernel `K`

In addition `Point_3` must provide `cartesian(int)` (true of every \cgal kernel point), and the
coordinates and `FT` must be number types that `CGAL::to_interval()` and `CGAL::is_finite()`
accept: the sites are checked for non-finite coordinates and the range search bounds them by
intervals.

\sa `ProximityGraphTraits_2`
*/
class ProximityGraphTraits_3
{
public:

/// \name Types
/// @{

/// the number type; the type of \f$ \beta \f$
typedef unspecified_type FT;

/// the point type
typedef unspecified_type Point_3;

/// @}

/// \name Predicates
/// @{

/*!
a predicate object that must provide
`CGAL::Bounded_side operator()(const Point_3& p, const Point_3& q, const Point_3& v, const FT& beta)`,
which returns the position of `v` relative to the lune of the \f$ \beta \f$-skeleton of `p` and `q`,
\f$ \beta \ge 1 \f$: `CGAL::ON_BOUNDED_SIDE` when \f$ \beta\,(v-p)\cdot(q-p) > |pv|^2 \f$ and
\f$ \beta\,(v-q)\cdot(p-q) > |qv|^2 \f$, `CGAL::ON_UNBOUNDED_SIDE` when one of the two inequalities
fails strictly (the left-hand side is smaller), `CGAL::ON_BOUNDARY` otherwise.
Used by `beta_skeleton()` and `relative_neighborhood_graph()` (\f$ \beta = 2 \f$) and by the
candidate filter of `euclidean_minimum_spanning_tree()`.
Model: `CGAL::Proximity_graphs::Functors::Side_of_beta_lune_3`.
*/
typedef unspecified_type Side_of_beta_lune_3;

/*!
a predicate object that must provide
`CGAL::Bounded_side operator()(const Point_3& p, const Point_3& q, const Point_3& t)`,
the position of `t` relative to the sphere of diameter `pq` (the diametral sphere of the Gabriel
test). Used by `gabriel_graph()` and by the candidate filter of the other lune graphs.
*/
typedef unspecified_type Side_of_bounded_sphere_3;

/*!
a predicate object that must provide
`CGAL::Comparison_result operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s)`,
which compares the distance from `p` to `q` with the distance from `r` to `s`. It orders the
candidate edges of the minimum spanning tree by exact length.
*/
typedef unspecified_type Compare_distance_3;

/*!
a predicate object that must provide
`CGAL::Oriented_side operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s, const Point_3& t)`,
the side of `t` relative to the sphere through `p`, `q`, `r`, `s`. The constructions use it to find
the groups of co-spherical cells that form one cell of the Delaunay subdivision.
Required by `DelaunayTriangulationTraits_3` already.
*/
typedef unspecified_type Side_of_oriented_sphere_3;

/*!
a predicate object that must provide
`CGAL::Bounded_side operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& t)`,
for four coplanar points, the position of `t` relative to the circle through `p`, `q`, `r`. Used
when all the sites are coplanar and the triangulation is two-dimensional, to find co-circular
groups of its faces. Required by `DelaunayTriangulationTraits_3` already.
*/
typedef unspecified_type Coplanar_side_of_bounded_circle_3;



/// @}

/// \name Access to the Predicate Objects
/// @{

/// returns a `Side_of_beta_lune_3` object
Side_of_beta_lune_3 side_of_beta_lune_3_object() const;

/// returns a `Side_of_bounded_sphere_3` object
Side_of_bounded_sphere_3 side_of_bounded_sphere_3_object() const;

/// returns a `Compare_distance_3` object
Compare_distance_3 compare_distance_3_object() const;

/// returns a `Side_of_oriented_sphere_3` object
Side_of_oriented_sphere_3 side_of_oriented_sphere_3_object() const;

/// returns a `Coplanar_side_of_bounded_circle_3` object
Coplanar_side_of_bounded_circle_3 coplanar_side_of_bounded_circle_3_object() const;



/// @}

};
