// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_FILTERED_PREDICATE_SELECTOR_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_FILTERED_PREDICATE_SELECTOR_H

#include <CGAL/Filtered_predicate.h>

#include <type_traits>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

template <class K, class = void>
struct Is_filtered_kernel : std::false_type {};

// Filtered kernels (Epick, Filtered_kernel<...>) name their exact ring kernel and their converters.
template <class K>
struct Is_filtered_kernel<K, std::void_t<typename K::Exact_kernel_rt, typename K::Approximate_kernel,
                                         typename K::C2E_rt, typename K::C2F>>
  : std::true_type {};

// `Predicate<K2>` evaluated exactly for a filtered kernel `K` (interval arithmetic first, then the
// exact ring type), and as written for any other kernel (exact for Epeck or Cartesian<Gmpq>, plain
// floating point for Simple_cartesian<double>).
template <class K, template <class> class Predicate, bool filtered = Is_filtered_kernel<K>::value>
struct Filtered_predicate_selector
{
  typedef Predicate<K> type;
};

template <class K, template <class> class Predicate>
struct Filtered_predicate_selector<K, Predicate, true>
{
  typedef CGAL::Filtered_predicate<Predicate<typename K::Exact_kernel_rt>,
                                   Predicate<typename K::Approximate_kernel>,
                                   typename K::C2E_rt, typename K::C2F> type;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_FILTERED_PREDICATE_SELECTOR_H
