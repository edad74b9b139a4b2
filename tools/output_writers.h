// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The output formats of the graph commands of the proximity_graph program: edges, JSON, PLY and
// SVG. They write through the buffered writer, to standard output or an Output_file.

#ifndef PROXIMITY_GRAPH_TOOLS_OUTPUT_WRITERS_H
#define PROXIMITY_GRAPH_TOOLS_OUTPUT_WRITERS_H

#include "buffered_writer.h"
#include "cli_error.h"
#include "output_file.h"
#include "progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pg_cli {

// ---------------------------------------------------------------------------------------------
// The data to write.

struct Graph_output
{
  std::string graph;                        // graph name as given on the command line
  std::string input;                        // input name as shown in messages
  int dimension = 2;
  std::size_t number_of_points = 0;
  const std::vector<double>* coordinates = nullptr;   // dimension numbers per point
  const std::vector<std::pair<std::size_t, std::size_t>>* edges = nullptr;
  const std::vector<std::vector<std::size_t>>* duplicate_groups = nullptr;
  // Parameters, in order, as (name, JSON value) pairs.
  std::vector<std::pair<std::string, std::string>> parameters;

  // Graphs that can mark edges as virtual (the pruned r-SIG); nullptr for the others, whose
  // output keeps its plain shape. is_virtual[e] != 0 marks edges[e].
  const std::vector<unsigned char>* is_virtual = nullptr;
  bool show_virtual = false;   // edges format: list the virtual edges too, as "i j virtual"
  // Edges at least this long are virtual; +infinity when nothing was pruned.
  double prune_threshold = std::numeric_limits<double>::infinity();
  // The radius of influence of every point (r-SIG), nullptr for the other graphs.
  const std::vector<double>* radius = nullptr;
  // The ellipsoid of influence of every point (esig): `dimension` semi-axes, ascending, and as
  // many unit directions of `dimension` numbers; nullptr for the other graphs.
  const std::vector<double>* semi_axes = nullptr;
  const std::vector<double>* axes = nullptr;
  // The k-nearest-neighbour graph says whether its edges are ordered pairs (i, j-th neighbour of
  // i); the other graphs are undirected and do not mention it.
  bool mentions_direction = false;
  bool directed = false;

  std::size_t number_of_virtual_edges() const
  {
    return is_virtual == nullptr ? 0 : std::size_t(std::count_if(is_virtual->begin(), is_virtual->end(),
                                                                 [](unsigned char v) { return v != 0; }));
  }
  bool edge_is_virtual(std::size_t e) const { return is_virtual != nullptr && (*is_virtual)[e] != 0; }
};

namespace internal {

// The length of the well-formed UTF-8 sequence at the start of `s` (1 to 4), or 0 when its first
// byte does not start one (a stray continuation byte, an overlong form, a surrogate, beyond
// U+10FFFF, or cut short).
inline std::size_t utf8_sequence_length(std::string_view s)
{
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char c = byte(0);
  if(c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;   // the range of the second byte
  if(c >= 0xC2 && c <= 0xDF) n = 2;
  else if(c == 0xE0) { n = 3; lo = 0xA0; }
  else if(c == 0xED) { n = 3; hi = 0x9F; }
  else if(c >= 0xE1 && c <= 0xEF) n = 3;
  else if(c == 0xF0) { n = 4; lo = 0x90; }
  else if(c == 0xF4) { n = 4; hi = 0x8F; }
  else if(c >= 0xF1 && c <= 0xF3) n = 4;
  if(n == 0 || s.size() < n || byte(1) < lo || byte(1) > hi) return 0;
  for(std::size_t i = 2; i < n; ++i)
    if(byte(i) < 0x80 || byte(i) > 0xBF) return 0;
  return n;
}

} // namespace internal

// A JSON string. Text that is not UTF-8 (file names may hold any bytes) stays valid JSON and loses
// nothing: each such byte b becomes the escape of U+DC00 + b, the convention by which Python and
// others carry undecodable bytes of file names (os.fsencode turns it back into the byte).
inline std::string json_string(std::string_view s)
{
  std::string r = "\"";
  while(!s.empty()) {
    const unsigned char c = static_cast<unsigned char>(s[0]);
    const std::size_t n = internal::utf8_sequence_length(s);
    char b[8];
    if(n == 0) {
      std::snprintf(b, sizeof(b), "\\udc%02x", c);
      r += b;
    } else if(n > 1) {
      r.append(s.data(), n);
    } else if(c == '"') r += "\\\"";
    else if(c == '\\') r += "\\\\";
    else if(c == '\n') r += "\\n";
    else if(c == '\t') r += "\\t";
    else if(c == '\r') r += "\\r";
    else if(c < 0x20 || c == 0x7f) {
      std::snprintf(b, sizeof(b), "\\u%04x", c);
      r += b;
    } else {
      r += char(c);
    }
    s.remove_prefix(n == 0 ? 1 : n);
  }
  return r + "\"";
}

// Text of an XML element: the markup characters escaped, and what XML 1.0 cannot hold (bytes that
// are not UTF-8, control characters) shown as U+FFFD, so that the document stays well formed.
inline void write_xml_text(Writer& w, std::string_view s)
{
  while(!s.empty()) {
    const unsigned char c = static_cast<unsigned char>(s[0]);
    const std::size_t n = internal::utf8_sequence_length(s);
    if(n == 0 || (n == 1 && c < 0x20 && c != '\t' && c != '\n' && c != '\r'))
      w << std::string_view("\xEF\xBF\xBD");
    else if(c == '<') w << std::string_view("&lt;");
    else if(c == '>') w << std::string_view("&gt;");
    else if(c == '&') w << std::string_view("&amp;");
    else w << s.substr(0, n);
    s.remove_prefix(n == 0 ? 1 : n);
  }
}

inline void report_progress(Progress* progress, std::size_t i, std::size_t n)
{
  if(progress != nullptr && (i & 0xffff) == 0 && n > 0)
    progress->fraction(double(i) / double(n));
}

// One edge "i j" per line; virtual edges are left out, or marked "i j virtual" with show_virtual.
inline void write_edges(Writer& w, const Graph_output& g, Progress* progress)
{
  const auto& edges = *g.edges;
  for(std::size_t i = 0; i < edges.size(); ++i) {
    report_progress(progress, i, edges.size());
    if(g.edge_is_virtual(i)) {
      if(g.show_virtual)
        w << edges[i].first << ' ' << edges[i].second << " virtual\n";
      continue;
    }
    w << edges[i].first << ' ' << edges[i].second << '\n';
  }
}

// A JSON number, or null for the infinities and NaN that JSON cannot express.
inline void write_json_number(Writer& w, double v)
{
  if(std::isfinite(v))
    w << v;
  else
    w << std::string_view("null");
}

inline void write_json(Writer& w, const Graph_output& g, Progress* progress)
{
  w << "{\n  \"graph\": " << json_string(g.graph)
    << ",\n  \"input\": " << json_string(g.input)
    << ",\n  \"dimension\": " << g.dimension
    << ",\n  \"number_of_points\": " << g.number_of_points
    << ",\n  \"parameters\": {";
  for(std::size_t i = 0; i < g.parameters.size(); ++i) {
    w << (i == 0 ? "" : ", ") << json_string(g.parameters[i].first) << ": " << g.parameters[i].second;
  }
  const auto& edges = *g.edges;
  w << '}';
  if(g.mentions_direction)
    w << ",\n  \"directed\": " << std::string_view(g.directed ? "true" : "false");
  w << ",\n  \"number_of_edges\": " << edges.size() << ",\n  \"edges\": [";
  for(std::size_t i = 0; i < edges.size(); ++i) {
    report_progress(progress, i, edges.size());
    w << (i == 0 ? "\n    [" : ",\n    [") << edges[i].first << ", " << edges[i].second << ']';
  }
  w << (edges.empty() ? "]" : "\n  ]");
  if(g.is_virtual != nullptr) {
    // The virtual edges stay in "edges"; "virtual" lists their positions there, ascending.
    w << ",\n  \"number_of_virtual_edges\": " << g.number_of_virtual_edges() << ",\n  \"virtual\": [";
    bool first = true;
    for(std::size_t i = 0; i < edges.size(); ++i) {
      if(!g.edge_is_virtual(i))
        continue;
      w << std::string_view(first ? "" : ", ") << i;
      first = false;
    }
    w << "],\n  \"prune_threshold\": ";
    write_json_number(w, g.prune_threshold);
  }
  const auto& groups = *g.duplicate_groups;
  w << ",\n  \"duplicate_groups\": [";
  for(std::size_t i = 0; i < groups.size(); ++i) {
    w << (i == 0 ? "\n    [" : ",\n    [");
    for(std::size_t k = 0; k < groups[i].size(); ++k)
      w << (k == 0 ? "" : ", ") << groups[i][k];
    w << ']';
  }
  w << (groups.empty() ? "]" : "\n  ]");
  if(g.radius != nullptr) {
    const auto& radius = *g.radius;
    w << ",\n  \"radius\": [";
    for(std::size_t i = 0; i < radius.size(); ++i) {
      w << (i == 0 ? "\n    " : ",\n    ");
      write_json_number(w, radius[i]);
    }
    w << (radius.empty() ? "]" : "\n  ]");
  }
  if(g.semi_axes != nullptr) {
    // per point: [a_1, ..., a_d] ascending, and the d unit directions [[...], ...] in that order
    const std::size_t d = std::size_t(g.dimension);
    const auto list = [&](const double* v) {
      w << '[';
      for(std::size_t k = 0; k < d; ++k) {
        w << std::string_view(k == 0 ? "" : ", ");
        write_json_number(w, v[k]);
      }
      w << ']';
    };
    w << ",\n  \"semi_axes\": [";
    for(std::size_t i = 0; i < g.number_of_points; ++i) {
      w << (i == 0 ? "\n    " : ",\n    ");
      list(g.semi_axes->data() + i * d);
    }
    w << (g.number_of_points == 0 ? "]" : "\n  ]") << ",\n  \"axes\": [";
    for(std::size_t i = 0; i < g.number_of_points; ++i) {
      w << (i == 0 ? "\n    [" : ",\n    [");
      for(std::size_t j = 0; j < d; ++j) {
        w << std::string_view(j == 0 ? "" : ", ");
        list(g.axes->data() + (i * d + j) * d);
      }
      w << ']';
    }
    w << (g.number_of_points == 0 ? "]" : "\n  ]");
  }
  w << "\n}\n";
}

inline void write_ply(Writer& w, const Graph_output& g, Progress* progress)
{
  const auto& c = *g.coordinates;
  const auto& edges = *g.edges;
  const std::size_t d = std::size_t(g.dimension);
  w << "ply\nformat ascii 1.0\ncomment " << g.graph << " graph computed by proximity_graph\n";
  if(d == 2)
    w << "comment 2D input: z = 0\n";
  if(g.directed)
    w << "comment directed edges: vertex2 is a nearest neighbour of vertex1, nearest first\n";
  if(g.is_virtual != nullptr)
    w << "comment virtual = 1: the edge was pruned as too long\n";
  w << "element vertex " << g.number_of_points << "\n"
    << "property double x\nproperty double y\nproperty double z\n";
  if(g.radius != nullptr)
    w << "property double radius\n";
  if(g.semi_axes != nullptr) {
    w << "comment semi_axis_j: the ellipsoid's semi-axes, ascending; axis_j_k: component k of the direction of semi-axis j\n";
    for(std::size_t j = 0; j < d; ++j)
      w << "property double semi_axis_" << j << '\n';
    for(std::size_t j = 0; j < d; ++j)
      for(std::size_t k = 0; k < d; ++k)
        w << "property double axis_" << j << '_' << k << '\n';
  }
  w << "element edge " << edges.size() << "\n"
    << "property int vertex1\nproperty int vertex2\n";
  if(g.is_virtual != nullptr)
    w << "property uchar virtual\n";
  w << "end_header\n";
  for(std::size_t i = 0; i < g.number_of_points; ++i) {
    w << c[d * i] << ' ' << c[d * i + 1] << ' ';
    if(d == 3)
      w << c[d * i + 2];
    else
      w << '0';
    if(g.radius != nullptr)
      w << ' ' << (*g.radius)[i];
    if(g.semi_axes != nullptr) {
      for(std::size_t j = 0; j < d; ++j)
        w << ' ' << (*g.semi_axes)[i * d + j];
      for(std::size_t j = 0; j < d * d; ++j)
        w << ' ' << (*g.axes)[i * d * d + j];
    }
    w << '\n';
  }
  for(std::size_t i = 0; i < edges.size(); ++i) {
    report_progress(progress, i, edges.size());
    w << edges[i].first << ' ' << edges[i].second;
    if(g.is_virtual != nullptr)
      w << std::string_view(g.edge_is_virtual(i) ? " 1" : " 0");
    w << '\n';
  }
}

// 2D only: the points and edges scaled to fit a canvas of about 1000 pixels, y axis up.
inline void write_svg(Writer& w, const Graph_output& g, Progress* progress)
{
  const auto& c = *g.coordinates;
  const auto& edges = *g.edges;
  const std::size_t n = g.number_of_points;
  double xmin = c[0], xmax = c[0], ymin = c[1], ymax = c[1];
  for(std::size_t i = 1; i < n; ++i) {
    xmin = std::min(xmin, c[2 * i]);
    xmax = std::max(xmax, c[2 * i]);
    ymin = std::min(ymin, c[2 * i + 1]);
    ymax = std::max(ymax, c[2 * i + 1]);
  }
  // Positions are fractions of the larger side, computed from halved coordinates: the side of
  // points spanning +-1e308 does not overflow, and one of subnormal size does not make the scale
  // 1000 / side infinite.
  const double half_wx = xmax * 0.5 - xmin * 0.5, half_wy = ymax * 0.5 - ymin * 0.5;
  double half_extent = std::max(half_wx, half_wy);
  if(!(half_extent > 0.0))   // one point, or all points equal
    half_extent = 1.0;
  const double target = 1000.0;
  const auto fraction = [&](double v, double vmin) { return (v * 0.5 - vmin * 0.5) / half_extent; };
  // Degenerate (collinear) input: give the flat side some room.
  const double min_side = 0.05 * target;
  const double drawn_w = half_wx / half_extent * target, drawn_h = half_wy / half_extent * target;
  const double draw_w = std::max(drawn_w, min_side);
  const double draw_h = std::max(drawn_h, min_side);

  // Point radius and stroke width from the typical spacing of the points in pixels: the mean
  // spacing over the drawing, and the median edge length, which is smaller in dense clusters.
  const double area = std::max(draw_w * draw_h, 1.0);
  double spacing = std::sqrt(area / double(std::max<std::size_t>(n, 1)));
  if(!edges.empty()) {
    std::vector<double> lengths;
    const std::size_t step = std::max<std::size_t>(1, edges.size() / 4096);
    for(std::size_t i = 0; i < edges.size(); i += step) {
      const std::size_t a = edges[i].first, b = edges[i].second;
      lengths.push_back(std::hypot(fraction(c[2 * a], c[2 * b]), fraction(c[2 * a + 1], c[2 * b + 1])) * target);
    }
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    const double median = lengths[lengths.size() / 2];
    if(median > 0.0)
      spacing = std::min(spacing, median);
  }
  const double radius = std::clamp(0.2 * spacing, 0.5, 4.0);
  const double stroke = std::clamp(0.08 * spacing, 0.2, 1.5);
  const double margin = 4.0 * radius + 10.0;
  const double width = draw_w + 2.0 * margin;
  const double height = draw_h + 2.0 * margin;
  const double ox = margin + 0.5 * (draw_w - drawn_w);
  const double oy = margin + 0.5 * (draw_h - drawn_h);

  auto X = [&](double x) { return ox + fraction(x, xmin) * target; };
  auto Y = [&](double y) { return height - (oy + fraction(y, ymin) * target); };   // y up

  w << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"";
  w.fixed(width, 1);
  w << "\" height=\"";
  w.fixed(height, 1);
  w << "\" viewBox=\"0 0 ";
  w.fixed(width, 1);
  w << ' ';
  w.fixed(height, 1);
  w << "\">\n<title>";
  // Graph names and file names go into XML text: escape the few special characters.
  const std::size_t n_virtual = g.number_of_virtual_edges();
  std::string title = g.graph + " graph of " + g.input + " (" + std::to_string(n) + " points, " +
                      std::to_string(edges.size()) + (g.directed ? " directed edges" : " edges") +
                      (n_virtual > 0 ? ", " + std::to_string(n_virtual) + " of them virtual" : std::string()) + ")";
  write_xml_text(w, title);
  w << "</title>\n<rect x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"#fbfbf8\"/>\n";
  if(g.directed) {
    // An arrowhead 6 stroke widths long whose tip stops at the rim of the target's dot.
    const double tip = 10.0 + 10.0 * radius / (6.0 * stroke);
    w << "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"";
    w.fixed(tip, 2);
    w << "\" refY=\"5\" markerWidth=\"6\" markerHeight=\"6\" orient=\"auto\">"
         "<path d=\"M 0 0 L 10 5 L 0 10 z\" fill=\"#2b5d9e\"/></marker></defs>\n";
  }
  auto draw_edges = [&](bool virtual_edges) {
    for(std::size_t i = 0; i < edges.size(); ++i) {
      report_progress(progress, i, edges.size());
      if(g.edge_is_virtual(i) != virtual_edges)
        continue;
      const std::size_t a = edges[i].first, b = edges[i].second;
      w << "<line x1=\"";
      w.fixed(X(c[2 * a]), 2);
      w << "\" y1=\"";
      w.fixed(Y(c[2 * a + 1]), 2);
      w << "\" x2=\"";
      w.fixed(X(c[2 * b]), 2);
      w << "\" y2=\"";
      w.fixed(Y(c[2 * b + 1]), 2);
      w << "\"/>\n";
    }
  };
  if(g.semi_axes != nullptr) {
    // The ellipses of influence, under the edges: the longest semi-axis along the rotated x axis
    // (the picture's y axis points down, so angles turn the other way).
    w << "<g class=\"ellipses\" fill=\"#e8c07d\" fill-opacity=\"0.12\" stroke=\"#b9770e\" stroke-opacity=\"0.5\" stroke-width=\"";
    w.fixed(0.5 * stroke, 2);
    w << "\">\n";
    const double unit = 0.5 / half_extent * target; // pixels per input unit
    for(std::size_t i = 0; i < n; ++i) {
      const double* a = g.semi_axes->data() + 2 * i;
      const double* e = g.axes->data() + 4 * i + 2; // the direction of the longer semi-axis
      const double angle = -std::atan2(e[1], e[0]) * 57.29577951308232;
      w << "<ellipse cx=\"";
      w.fixed(X(c[2 * i]), 2);
      w << "\" cy=\"";
      w.fixed(Y(c[2 * i + 1]), 2);
      w << "\" rx=\"";
      w.fixed(std::min(a[1] * unit, 1e6), 2);
      w << "\" ry=\"";
      w.fixed(std::min(a[0] * unit, 1e6), 2);
      w << "\" transform=\"rotate(";
      w.fixed(angle, 2);
      w << ' ';
      w.fixed(X(c[2 * i]), 2);
      w << ' ';
      w.fixed(Y(c[2 * i + 1]), 2);
      w << ")\"/>\n";
    }
    w << "</g>\n";
  }
  w << "<g stroke=\"#2b5d9e\" stroke-width=\"";
  w.fixed(stroke, 2);
  w << "\" stroke-linecap=\"round\" stroke-opacity=\"0.85\"";
  if(g.directed)
    w << " marker-end=\"url(#arrow)\"";
  w << ">\n";
  draw_edges(false);
  w << "</g>\n";
  if(n_virtual > 0) {
    // Virtual (pruned) edges: dashed and lighter, under the points.
    w << "<g class=\"virtual\" stroke=\"#7f8c8d\" stroke-width=\"";
    w.fixed(stroke, 2);
    w << "\" stroke-dasharray=\"";
    w.fixed(4.0 * stroke + 2.0, 2);
    w << ' ';
    w.fixed(3.0 * stroke + 2.0, 2);
    w << "\" stroke-opacity=\"0.85\">\n";
    draw_edges(true);
    w << "</g>\n";
  }
  w << "<g fill=\"#c0392b\">\n";
  for(std::size_t i = 0; i < n; ++i) {
    w << "<circle cx=\"";
    w.fixed(X(c[2 * i]), 2);
    w << "\" cy=\"";
    w.fixed(Y(c[2 * i + 1]), 2);
    w << "\" r=\"";
    w.fixed(radius, 2);
    w << "\"/>\n";
  }
  w << "</g>\n</svg>\n";
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_OUTPUT_WRITERS_H
