/*!
\ingroup PkgProximityGraphsConcepts
\cgalConcept

The requirements on the `geom_traits` of the constructions that work in any dimension without a
triangulation: the Gabriel graph, the relative neighbourhood graph, the β-skeleton and the
Euclidean minimum spanning tree of `Point_d`, the Delaunay graphs of `Point_d` (also through
\cgal's `Delaunay_triangulation`, up to 6 dimensions), and, for points of every dimension, the
sphere-of-influence, unit disk and nearest-neighbour graphs, the nearest centroid neighbours and
the classifier.

These engines read the coordinates once into arrays of `FT` and make every decision with the
package's own exact predicates on them (intervals first, then exact arithmetic), so the kernel is
needed only for its number type and its coordinate access. Any \cgal kernel is a model:
`CGAL::Epick`, `CGAL::Epeck`, `CGAL::Cartesian<CGAL::Gmpq>`, `CGAL::Epick_d`, `CGAL::Epeck_d`.

\cgalHasModel every \cgal kernel, 2D, 3D and dD

\sa `ProximityGraphTraits_2`, `ProximityGraphTraits_3`
*/
class ProximityGraphKernel_d
{
public:

/// \name Types
/// @{

/// the number type of the coordinates: `double` or an exact number type accepted by
/// `CGAL::to_interval()`; a floating-point type other than `double` is refused at compile time
typedef unspecified_type FT;

/// the point type; `p[k]` gives coordinate `k` as a value convertible to `FT`
typedef unspecified_type Point;

/// @}

/// \name Dimension
/// @{

/// the dimension of a point, fixed by the point type (`Point_2`, `Point_3`) or read from the
/// point (`Point_d::dimension()`); every point of one input must have the same
int dimension(const Point& p) const;

/// @}
};
