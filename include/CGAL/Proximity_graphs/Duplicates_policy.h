// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_DUPLICATES_POLICY_H
#define CGAL_PROXIMITY_GRAPHS_DUPLICATES_POLICY_H

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

What to do with input points that coincide exactly.
*/
enum class Duplicates_policy
{
  /// Coincident points form one site, represented by the lowest input index of the group; the other
  /// members of the group get no edge. The groups can be retrieved with
  /// `parameters::duplicate_groups_output()`. This is the default.
  merge,
  /// Coincident points are an error: `Invalid_input` is thrown, naming the first duplicate.
  reject
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_DUPLICATES_POLICY_H
