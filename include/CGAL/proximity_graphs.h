// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_H
#define CGAL_PROXIMITY_GRAPHS_H

/// \file proximity_graphs.h
/// Includes every header of the package.

#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Ellipsoidal_influence_graph.h>
#include <CGAL/Proximity_graphs/Graph_verification.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Intersection_point.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Neighborhood.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/Proximity_graph_traits_2.h>
#include <CGAL/Proximity_graphs/Proximity_graph_traits_3.h>
#include <CGAL/Proximity_graphs/Surface_path_tables.h>
#include <CGAL/Proximity_graphs/Training_set_selection.h>
#include <CGAL/Proximity_graphs/beta_skeleton.h>
#include <CGAL/Proximity_graphs/boost_graph.h>
#include <CGAL/Proximity_graphs/delaunay_graph.h>
#include <CGAL/Proximity_graphs/delaunay_graph_builder.h>
#include <CGAL/Proximity_graphs/delaunay_triangulation_edges.h>
#include <CGAL/Proximity_graphs/distance_predicates.h>
#include <CGAL/Proximity_graphs/duplicate_points.h>
#include <CGAL/Proximity_graphs/edge_pruning.h>
#include <CGAL/Proximity_graphs/ellipsoidal_sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/euclidean_minimum_spanning_tree.h>
#include <CGAL/Proximity_graphs/function_objects.h>
#include <CGAL/Proximity_graphs/gabriel_graph.h>
#include <CGAL/Proximity_graphs/graph_kinds.h>
#include <CGAL/Proximity_graphs/k_nearest_neighbor_graph.h>
#include <CGAL/Proximity_graphs/make_graph.h>
#include <CGAL/Proximity_graphs/nearest_centroid_neighbors.h>
#include <CGAL/Proximity_graphs/point_cloud_intersection.h>
#include <CGAL/Proximity_graphs/nearest_neighbor_classifier.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/relative_neighborhood_graph.h>
#include <CGAL/Proximity_graphs/shortest_paths.h>
#include <CGAL/Proximity_graphs/smallest_eigenvector.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/surface_kernels.h>
#include <CGAL/Proximity_graphs/training_neighborhoods.h>
#include <CGAL/Proximity_graphs/training_set_cleaning.h>
#include <CGAL/Proximity_graphs/training_set_editing.h>
#include <CGAL/Proximity_graphs/unit_disk_graph.h>
#include <CGAL/Proximity_graphs/verify_graph.h>

#endif // CGAL_PROXIMITY_GRAPHS_H
