// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_POINT_RANGE_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_POINT_RANGE_H

#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/internal/input/Point_dimension.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// A chain of named parameters as the package's chain type, so that package options can be added.
template <class T, class Tag, class Base>
Named_parameters<T, Tag, Base> extend(const CGAL::Named_function_parameters<T, Tag, Base>& np) { return np; }

// The `geom_traits` named parameter, `Default` when it is not given.
template <class NP, class Default>
struct Geom_traits_of
{
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t, NP, Default>::type type;
  static type get(const NP& np)
  {
    return parameters::choose_parameter<type>(parameters::get_parameter(np, CGAL::internal_np::geom_traits));
  }
};

// The one decoding of a point range and its named parameters: the point map (default identity),
// the point type and its kernel. `Default_traits` is what `geom_traits` defaults to; each family
// passes its own (manual, section "Customization by Family").
template <class PointRange, class NP, class DefaultTraits = void>
struct Point_range
{
  typedef typename std::iterator_traits<typename PointRange::const_iterator>::value_type Value_type;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::point_t, NP, CGAL::Identity_property_map<Value_type>>::type Point_map;
  typedef std::decay_t<typename boost::property_traits<Point_map>::value_type> Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  typedef std::conditional_t<std::is_void<DefaultTraits>::value, Kernel, DefaultTraits> Default_traits;
  typedef typename Geom_traits_of<NP, Default_traits>::type Geom_traits;

  static Point_map point_map(const NP& np)
  {
    return parameters::choose_parameter<Point_map>(parameters::get_parameter(np, CGAL::internal_np::point_map));
  }
  static Geom_traits geom_traits(const NP& np) { return Geom_traits_of<NP, Default_traits>::get(np); }
};

// The largest number of input points, duplicates included, that the package takes: the
// triangulation engine numbers its sites with 32-bit ids whose two top bits it keeps for flags.
constexpr std::size_t maximum_number_of_points = 1073741822; // 2^30 - 2

inline void check_number_of_points(std::size_t n)
{
  if(n > maximum_number_of_points)
    throw Invalid_input("too many points: at most " + std::to_string(maximum_number_of_points) + " are supported");
}

// One message per error kind, naming the point by its position in the range.
inline Invalid_input not_finite_error(std::size_t index)
{
  return Invalid_input("point " + std::to_string(index) + " has a coordinate that is not a finite number", index);
}

inline Invalid_input dimension_error(std::size_t index, int d, int d0)
{
  return Invalid_input("point " + std::to_string(index) + " has " + std::to_string(d) + " coordinates, point 0 has " +
                         std::to_string(d0),
                       index);
}

inline Invalid_input duplicate_error(std::size_t index, std::size_t earlier)
{
  return Invalid_input("point " + std::to_string(index) + " coincides with point " + std::to_string(earlier), index);
}

// Whether a coordinate is a finite number (an exact number always is). The Delaunay engine needs
// no more: it decides with the kernel's predicates on the coordinates themselves.
template <class FT>
bool is_finite_coordinate(const FT& x)
{
  return CGAL::is_finite(x);
}

// The metric engine, the classifier and the surface bound their errors in double: a coordinate
// must also have a finite double approximation. Checks both, with the message that fits.
template <class FT>
void check_double_range(const FT& x, std::size_t index)
{
  if(std::isfinite(CGAL::to_double(x))) return;
  if(std::is_floating_point<FT>::value || !CGAL::is_finite(x)) throw not_finite_error(index);
  throw Invalid_input("point " + std::to_string(index) +
                        " has a coordinate beyond the range of double, which this construction needs",
                      index);
}

template <class NP>
Duplicates_policy duplicates_policy_of(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::duplicates_policy),
                                      Duplicates_policy::merge);
}

// Writes the groups of coincident points to the `duplicate_groups_output` parameter, if any.
template <class Groups, class NP>
void report_duplicate_groups(const Groups& groups, const NP& np)
{
  auto out = parameters::choose_parameter<CGAL::Emptyset_iterator>(
    parameters::get_parameter(np, internal_np::duplicate_groups_output));
  for(const auto& g : groups) *out++ = g;
}

// With `Duplicates_policy::reject`, the error naming the first input point that repeats an
// earlier one; `groups` are sorted, lowest index first.
template <class Groups>
void reject_duplicate_groups(const Groups& groups)
{
  if(groups.empty()) return;
  std::size_t first = std::size_t(-1), earlier = 0;
  for(const auto& g : groups)
    if(g[1] < first) { first = g[1]; earlier = g[0]; }
  throw duplicate_error(first, earlier);
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_POINT_RANGE_H
