// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The graphs of double points (Epick), sequential or parallel.

#include "library_calls.h"

namespace pg_python {

Graph_data build_graph_inexact(const Points& points, const Graph_request& request)
{
  if(request.parallel) return build_graph<Inexact_kernel, CGAL::Parallel_if_available_tag>(points, request);
  return build_graph<Inexact_kernel, CGAL::Sequential_tag>(points, request);
}

} // namespace pg_python
