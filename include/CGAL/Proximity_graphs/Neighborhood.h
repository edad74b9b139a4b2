// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_NEIGHBORHOOD_H
#define CGAL_PROXIMITY_GRAPHS_NEIGHBORHOOD_H

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

Which points of the boundary of an edge's neighbourhood (diametral ball, lune) count as lying in it.

An edge `pq` of a lune or ball graph is removed when another input point lies in its neighbourhood.
With `open` (the default) only points strictly inside remove it; with `closed` points on the
boundary remove it too, so the closed graph is always a subgraph of the open one.
*/
enum class Neighborhood
{
  open,  ///< only the interior of the neighbourhood removes an edge (default)
  closed ///< the interior and the boundary remove an edge
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_NEIGHBORHOOD_H
