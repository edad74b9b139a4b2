// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// The implicit function of a point-cloud surface over a plane section, with Euclidean and with
// geodesic weights, on the r-sphere-of-influence graph and on the ellipsoidal one. The cloud is a sheet folded into a "C" around a thin cavity: two walls 0.08
// apart, joined by a half cylinder; from the middle of the cavity the support of the weights
// (about 0.07) reaches both walls. The section y = 0.5 crosses both walls and the fold. The image
// (left: Euclidean, right: geodesic) shows f in a blue-white-red map (blue negative, red positive,
// saturated at |f| = 0.04), its zero level in black and the cloud points within 0.008 of the
// section in green; the top row is built on the r-SIG, the bottom row on the ellipsoidal r-SIG.
// Euclidean weights average both walls inside the cavity and make a false surface there; geodesic
// weights, which reach the far wall only around the fold, do not. (The
// light specks away from the cloud on the left: Euclidean supports of only two points, which leave
// the normal undetermined.)
//
// Usage: surface_section [data directory (unused)] [output.png]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;

namespace {

const double pi = 3.141592653589793;

// --- A minimal PNG writer: 8-bit RGB, no filtering, zlib "stored" (uncompressed) deflate blocks.

std::uint32_t crc32(const std::uint8_t* data, std::size_t n, std::uint32_t crc = 0)
{
  crc = ~crc;
  for(std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for(int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) // big-endian, as PNG and zlib want
{
  for(int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(v >> shift));
}

void put_chunk(std::ofstream& file, const char* type, const std::vector<std::uint8_t>& data)
{
  std::vector<std::uint8_t> chunk;
  put32(chunk, std::uint32_t(data.size()));
  chunk.insert(chunk.end(), type, type + 4);
  chunk.insert(chunk.end(), data.begin(), data.end());
  put32(chunk, crc32(chunk.data() + 4, chunk.size() - 4)); // over the type and the data
  file.write(reinterpret_cast<const char*>(chunk.data()), std::streamsize(chunk.size()));
}

// `rgb` holds width * height pixels, row by row from the top.
bool write_png(const std::string& path, std::size_t width, std::size_t height, const std::vector<std::uint8_t>& rgb)
{
  std::ofstream file(path, std::ios::binary);
  if(!file) return false;
  const std::uint8_t signature[8] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};
  file.write(reinterpret_cast<const char*>(signature), 8);
  std::vector<std::uint8_t> header;
  put32(header, std::uint32_t(width));
  put32(header, std::uint32_t(height));
  header.insert(header.end(), {8, 2, 0, 0, 0}); // 8 bits, RGB, deflate, adaptive filters, no interlace
  put_chunk(file, "IHDR", header);
  std::vector<std::uint8_t> raw; // each row starts with its filter type, 0 (none)
  for(std::size_t y = 0; y < height; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgb.begin() + std::ptrdiff_t(3 * width * y), rgb.begin() + std::ptrdiff_t(3 * width * (y + 1)));
  }
  std::vector<std::uint8_t> z = {0x78, 0x01}; // zlib header: deflate, 32K window, no dictionary
  for(std::size_t at = 0; at < raw.size(); at += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    z.push_back(at + n == raw.size() ? 1 : 0); // BFINAL on the last block, BTYPE 00 (stored)
    z.insert(z.end(), {std::uint8_t(n), std::uint8_t(n >> 8), std::uint8_t(~n), std::uint8_t(~n >> 8)});
    z.insert(z.end(), raw.begin() + std::ptrdiff_t(at), raw.begin() + std::ptrdiff_t(at + n));
  }
  std::uint32_t a = 1, b = 0; // Adler-32 of the uncompressed data
  for(std::uint8_t c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  put32(z, (b << 16) | a);
  put_chunk(file, "IDAT", z);
  put_chunk(file, "IEND", {});
  return bool(file);
}

// --- The cloud and the picture.

// Walls z = 0 and z = gap over the unit square, joined along x = 1 by a half cylinder; uniform over the area.
std::vector<Point_3> folded_sheet(std::size_t n, double gap)
{
  std::mt19937_64 g(22);
  std::uniform_real_distribution<double> u(0, 1);
  const double radius = gap / 2, total = 2 + pi * radius;
  std::vector<Point_3> p;
  for(std::size_t i = 0; i < n; ++i) {
    const double t = total * u(g), y = u(g);
    if(t < 1)
      p.emplace_back(t, y, 0.0);
    else if(t < 2)
      p.emplace_back(t - 1, y, gap);
    else {
      const double a = (t - 2) / radius;
      p.emplace_back(1 + radius * std::sin(a), y, radius - radius * std::cos(a));
    }
  }
  return p;
}

// Blue (negative) to white (0) to red (positive), saturated at |f| = scale.
std::array<std::uint8_t, 3> diverging(double f, double scale)
{
  const double t = std::max(-1.0, std::min(1.0, f / scale));
  const double blue[3] = {59, 76, 192}, red[3] = {180, 4, 38};
  const double* end = t < 0 ? blue : red;
  std::array<std::uint8_t, 3> c;
  for(int k = 0; k < 3; ++k) c[std::size_t(k)] = std::uint8_t(std::lround(255 + std::abs(t) * (end[k] - 255)));
  return c;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string output = argc > 2 ? argv[2] : "surface_section.png";
  const double gap = 0.08, section_y = 0.5;
  const std::vector<Point_3> cloud = folded_sheet(8000, gap);

  // The window of the section: x across the fold, z across both walls.
  const std::size_t width = 300, height = 120, margin = 8;
  const double x0 = 0.45, z0 = -0.1, pixel = 0.7 / double(width); // z up to z0 + height * pixel = 0.18
  const std::size_t image_width = 2 * width + 3 * margin, image_height = 2 * height + 3 * margin;
  std::vector<std::uint8_t> rgb(3 * image_width * image_height, 255);

  std::size_t false_crossings[2][2] = {{0, 0}, {0, 0}}; // [graph][distance]
  for(int panel = 0; panel < 4; ++panel) {
    const int k = panel % 2, g = panel / 2;
    std::size_t& false_crossing = false_crossings[g][k];
    PG::Point_set_surface_options o;
    o.distance = k == 0 ? PG::Surface_distance::euclidean : PG::Surface_distance::geodesic;
    o.graph = g == 0 ? PG::Surface_graph::r_sphere_of_influence : PG::Surface_graph::ellipsoidal_sphere_of_influence;
    o.eta = 6;
    const PG::Point_set_surface_3<K> surface(cloud, o);
    // f at the pixel centres; row 0 is the top of the picture.
    std::vector<double> f(width * height);
    for(std::size_t r = 0; r < height; ++r)
      for(std::size_t c = 0; c < width; ++c)
        f[r * width + c] = surface(Point_3(x0 + (double(c) + 0.5) * pixel, section_y, z0 + (double(height - r) - 0.5) * pixel));
    const auto crossing = [&](std::size_t i, std::size_t j) { // a zero of f between two pixels, not a jump of its sign
      return (f[i] > 0) != (f[j] > 0) && std::abs(f[i] - f[j]) < 3 * pixel;
    };
    const std::size_t left = margin + std::size_t(k) * (width + margin), top = margin + std::size_t(g) * (height + margin);
    for(std::size_t r = 0; r < height; ++r)
      for(std::size_t c = 0; c < width; ++c) {
        const std::size_t i = r * width + c;
        const bool zero = (c + 1 < width && crossing(i, i + 1)) || (r + 1 < height && crossing(i, i + width));
        const std::array<std::uint8_t, 3> colour = zero ? std::array<std::uint8_t, 3>{{0, 0, 0}} : diverging(f[i], 0.04);
        std::copy(colour.begin(), colour.end(), rgb.begin() + std::ptrdiff_t(3 * ((top + r) * image_width + left + c)));
      }
    // Zero crossings inside the cavity, away from the fold and the walls: there should be none.
    for(std::size_t c = 0; c < width; ++c) {
      const double x = x0 + (double(c) + 0.5) * pixel;
      if(x > 0.9) continue;
      for(std::size_t r = 0; r + 1 < height; ++r) {
        const double z = z0 + (double(height - r) - 0.5) * pixel;
        if(z < 0.8 * gap && z - pixel > 0.2 * gap && crossing(r * width + c, (r + 1) * width + c)) ++false_crossing;
      }
    }
    // The cloud points near the section, as 2 x 2 green dots.
    for(const Point_3& p : cloud) {
      if(std::abs(p.y() - section_y) > 0.008) continue;
      const double c = (p.x() - x0) / pixel, r = double(height) - (p.z() - z0) / pixel;
      if(c < 0 || r < 0 || c >= double(width - 1) || r >= double(height - 1)) continue;
      for(std::size_t dr = 0; dr < 2; ++dr)
        for(std::size_t dc = 0; dc < 2; ++dc) {
          std::uint8_t* px = &rgb[3 * ((top + std::size_t(r) + dr) * image_width + left + std::size_t(c) + dc)];
          px[0] = 0;
          px[1] = 150;
          px[2] = 0;
        }
    }
  }

  std::cout << cloud.size() << " points on a folded sheet, walls " << gap << " apart\n"
            << "zero crossings of f inside the cavity along the section:\n"
            << "  r-SIG: Euclidean " << false_crossings[0][0] << ", geodesic " << false_crossings[0][1] << "\n"
            << "  ellipsoidal r-SIG: Euclidean " << false_crossings[1][0] << ", geodesic " << false_crossings[1][1] << "\n";
  if(!write_png(output, image_width, image_height, rgb)) {
    std::cerr << "cannot write " << output << "\n";
    return 1;
  }
  std::cout << "wrote " << output << " (" << image_width << " x " << image_height << ")\n";
  // The point of the picture: a false surface in the cavity with Euclidean weights only.
  if(false_crossings[0][1] != 0 || false_crossings[1][1] != 0 || false_crossings[0][0] == 0) {
    std::cerr << "unexpected zero crossings inside the cavity\n";
    return 1;
  }
  return 0;
}
