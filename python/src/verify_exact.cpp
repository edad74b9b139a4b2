// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// verify_graph() on exact rational points (Epeck), the true graph built sequentially or in parallel.

#include "library_calls.h"

namespace pg_python {

Verification verify_exact(const Points& points, const Graph_request& request, const std::vector<PG::Edge>& candidate)
{
  if(request.parallel) return verify<Exact_kernel, CGAL::Parallel_if_available_tag>(points, request, candidate);
  return verify<Exact_kernel, CGAL::Sequential_tag>(points, request, candidate);
}

} // namespace pg_python
