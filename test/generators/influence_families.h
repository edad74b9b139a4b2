// Seeded families of generated inputs for the property tests of the radius-based graphs
// (test/property/test_influence_graphs.cpp) and of the ellipsoidal r-sphere-of-influence
// graph (test/property/test_ellipsoidal_influence.cpp): larger inputs for 2D and 3D (up
// to 40 points, so that r = 8 or k = 8 have enough sites), the 5D families (lattices,
// co-spherical shells, duplicated rows, random doubles, scaled and perturbed variants),
// and the sweep that mixes them with the small sets of point_generators.h.
//
// Each test puts its own lists together from these families, adds its own, and keeps
// its order and parameters: which family and which points an input index gives depends
// on them, and a failing input is regenerated from (seed, index) alone.

#ifndef PG_GENERATORS_INFLUENCE_FAMILIES_H
#define PG_GENERATORS_INFLUENCE_FAMILIES_H

#include "generators/point_generators.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <utility>
#include <vector>

namespace pg_gen {

// A named generator of point sets.
template <std::size_t D>
using Family = std::pair<const char*, std::function<Points<D>(Engine&)>>;

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

// `inside` of the n points in a cube of side 1e-6 inside the unit box (by default, or if
// `inside` exceeds n: half of them), the others spread over the box.
template <std::size_t D>
Points<D> clustered(Engine& e, std::size_t n, std::size_t inside = std::size_t(-1))
{
  if (inside > n) inside = n / 2;
  Points<D> p = uniform_doubles<D>(e, n - inside, 0.0, 1.0);
  const auto corner = uniform_doubles<D>(e, 1, 0.2, 0.8)[0];
  for (std::size_t k = 0; k < inside; ++k) {
    Point<D> q;
    for (std::size_t c = 0; c < D; ++c) q[c] = corner[c] + random_real(e, 0.0, 1e-6);
    p.push_back(q);
  }
  shuffle(e, p);
  return p;
}

// Between `min_points` and 40 points of the integer grid of side 7 (2D, 49 points) or 4
// (3D, 64 points).
template <std::size_t D>
Points<D> grid_subset(Engine& e, std::size_t min_points)
{
  static_assert(D == 2 || D == 3, "2D or 3D");
  const std::size_t side = D == 2 ? 7 : 4;
  return random_subset(e, integer_grid<D>(side), small_size(e, min_points, 40));
}

// Between 3 and 40 points of {0,1,2}^5.
inline Points<5> lattice_5(Engine& e) { return random_subset(e, integer_grid<5>(3), small_size(e, 3, 40)); }

// All points of {-1,0,1}^5 with squared norm 2 (40 points): all of them at the same
// distance from the origin, and pairwise squared distances in {2, 4, 6, 8}.
inline Points<5> norm2_shell_5()
{
  Points<5> p;
  for (const auto& q : integer_grid<5>(3)) {
    Point<5> c;
    double s = 0;
    for (std::size_t k = 0; k < 5; ++k) c[k] = q[k] - 1, s += c[k] * c[k];
    if (s == 2) p.push_back(c);
  }
  return p;
}

// ---------------------------------------------------------------------------
// Families of any dimension
// ---------------------------------------------------------------------------

// Between lo and hi uniform random doubles in [-1, 1]^D.
template <std::size_t D>
Family<D> uniform_family(const char* name, std::size_t lo, std::size_t hi)
{
  return {name, [lo, hi](Engine& e) { return uniform_doubles<D>(e, small_size(e, lo, hi)); }};
}

// Between lo and hi random points of {0, ..., max_coordinate}^D (with repetitions).
template <std::size_t D>
Family<D> small_integers_family(const char* name, std::size_t lo, std::size_t hi, long long max_coordinate)
{
  return {name, [lo, hi, max_coordinate](Engine& e) {
            Points<D> p;
            for (std::size_t k = 0, n = small_size(e, lo, hi); k < n; ++k)
              p.push_back(random_integer_point<D>(e, 0, max_coordinate));
            return p;
          }};
}

// Between lo and hi exactly collinear points.
template <std::size_t D>
Family<D> collinear_family(const char* name, std::size_t lo, std::size_t hi)
{
  return {name, [lo, hi](Engine& e) { return collinear<D>(e, small_size(e, lo, hi)); }};
}

// Between min_points and 40 points, half of them in a cube of side 1e-6.
template <std::size_t D>
Family<D> clustered_family(std::size_t min_points)
{
  return {"clustered", [min_points](Engine& e) {
            const std::size_t n = small_size(e, min_points, 40);
            return clustered<D>(e, n, n / 2);
          }};
}

// ---------------------------------------------------------------------------
// Larger families for 2D and 3D
// ---------------------------------------------------------------------------

template <std::size_t D>
Family<D> grid_large_family(std::size_t min_points)
{
  return {"grid-large", [min_points](Engine& e) { return grid_subset<D>(e, min_points); }};
}

// A whole integer box of 6 to 36 (2D) or 8 to 48 (3D) points, shuffled.
template <std::size_t D>
Family<D> full_box_family()
{
  return {"full-box", [](Engine& e) {
            Points<D> p;
            if constexpr (D == 2) p = integer_box<2>({small_size(e, 2, 6), small_size(e, 3, 6)});
            else p = integer_box<3>({small_size(e, 2, 3), small_size(e, 2, 4), small_size(e, 2, 4)});
            shuffle(e, p);
            return p;
          }};
}

// A grid subset, scaled by 2^exponent or 2^-exponent half of the time, with coordinates moved
// by one ulp with the given probability.
template <std::size_t D>
Family<D> grid_ulp_family(std::size_t min_points, int exponent, double probability)
{
  return {"grid-ulp", [min_points, exponent, probability](Engine& e) {
            Points<D> p = grid_subset<D>(e, min_points);
            if (coin(e)) p = scaled<D>(p, coin(e) ? exponent : -exponent);
            return ulp_perturbed<D>(e, p, probability);
          }};
}

// 9 to 30 co-circular (2D) or co-spherical (3D) lattice points plus up to 4 integer points.
template <std::size_t D>
Family<D> cospherical_large_family()
{
  return {"cospherical-large", [](Engine& e) {
            if constexpr (D == 2) {
              Points<2> p = random_subset(e, circle_lattice_points(coin(e) ? 65 : 325), small_size(e, 9, 30));
              for (std::size_t k = 0, m = small_size(e, 0, 4); k < m; ++k) p.push_back(random_integer_point<2>(e, -70, 70));
              shuffle(e, p);
              return p;
            } else {
              Points<3> p = random_subset(e, sphere_lattice_points(coin(e) ? 3 : 9), small_size(e, 9, 30));
              for (std::size_t k = 0, m = small_size(e, 0, 4); k < m; ++k) p.push_back(random_integer_point<3>(e, -10, 10));
              shuffle(e, p);
              return p;
            }
          }};
}

// 9 to 36 points of the 6x6 integer grid embedded in a plane of 3D space.
inline Family<3> coplanar_large_family()
{
  return {"coplanar-large", [](Engine& e) {
            return embed_in_plane(e, random_subset(e, integer_grid<2>(6), small_size(e, 9, 36)), coin(e));
          }};
}

// ---------------------------------------------------------------------------
// 5D families
// ---------------------------------------------------------------------------

// The families that both 5D lists begin with, in this order: lattice subsets, hypercube
// vertices, cross-polytope vertices (3 to 11 and, half of the time, the centre), 4 to 40 points
// of norm2_shell_5() (under `shell_name`; half of the time with the origin, its centre), and
// small integer points of {0,1,2}^5.
inline std::vector<Family<5>> common_families_5(const char* shell_name)
{
  std::vector<Family<5>> f;
  f.emplace_back("lattice", lattice_5);
  f.emplace_back("hypercube-vertices", [](Engine& e) {
    return random_subset(e, integer_grid<5>(2), small_size(e, 3, 32));
  });
  f.emplace_back("cross-polytope", [](Engine& e) {
    Points<5> p;
    for (std::size_t k = 0; k < 5; ++k)
      for (double s : {-1.0, 1.0}) {
        Point<5> q{};
        q[k] = s;
        p.push_back(q);
      }
    if (coin(e)) p.push_back(Point<5>{});
    return random_subset(e, p, small_size(e, 3, 11));
  });
  f.emplace_back(shell_name, [shell = norm2_shell_5()](Engine& e) {
    Points<5> p = random_subset(e, shell, small_size(e, 4, 40));
    if (coin(e)) p.push_back(Point<5>{});
    shuffle(e, p);
    return p;
  });
  f.push_back(small_integers_family<5>("small-integers", 3, 40, 2));
  return f;
}

// 2 to 5 copies of one point.
inline Family<5> all_equal_family()
{
  return {"all-equal", [](Engine& e) { return Points<5>(small_size(e, 2, 5), uniform_doubles<5>(e, 1)[0]); }};
}

// A lattice subset scaled by 2^400 or 2^-400.
inline Family<5> huge_or_tiny_family()
{
  return {"huge-or-tiny", [](Engine& e) { return scaled<5>(lattice_5(e), coin(e) ? 400 : -400); }};
}

// A lattice subset, scaled by 2^exponent or 2^-exponent half of the time, with a fifth of the
// coordinates moved by one ulp.
inline Family<5> lattice_ulp_family(int exponent)
{
  return {"lattice-ulp", [exponent](Engine& e) {
            Points<5> p = lattice_5(e);
            if (coin(e)) p = scaled<5>(p, coin(e) ? exponent : -exponent);
            return ulp_perturbed<5>(e, p, 0.2);
          }};
}

// ---------------------------------------------------------------------------
// Sweeps
// ---------------------------------------------------------------------------

// Input number `index` (base seed `seed`) taken from families[slot % size], with an engine of
// its own seeded from (seed, index, salt, D).
template <std::size_t D>
Named_points<D> family_input(const std::vector<Family<D>>& families, std::size_t slot, std::uint32_t salt,
                             std::uint64_t seed, std::size_t index)
{
  const auto& f = families[slot % families.size()];
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(index), salt, std::uint32_t(D)};
  Engine e(seq);
  return {f.first, f.second(e)};
}

// Input number `index` of a sweep: in 2D and 3D two thirds come from generate<D> (the small
// degenerate sets) and every third from `families`, in turn; in other dimensions all come from
// `families`. The input depends on (seed, index, salt, D) only.
template <std::size_t D>
Named_points<D> sweep_input(const std::vector<Family<D>>& families, std::uint32_t salt, std::uint64_t seed,
                            std::size_t index)
{
  if constexpr (D == 2 || D == 3) {
    if (index % 3 != 2) return generate<D>(seed, index);
    return family_input<D>(families, index / 3, salt, seed, index);
  } else {
    return family_input<D>(families, index, salt, seed, index);
  }
}

} // namespace pg_gen

#endif // PG_GENERATORS_INFLUENCE_FAMILIES_H
