// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the binary PLY seeds of the mesh reader's fuzz target into the directory given as the
// argument: a few vertices and faces in binary_little_endian and binary_big_endian, with float,
// double and integer coordinates, and the binary inputs of the findings fixed in the reader. Made at
// build time, so that no binary file is kept in the sources.

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Writer
{
  std::string bytes;
  bool big_endian;

  template <class T>
  void put(T v)
  {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if(big_endian)
      for(std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    bytes.append(reinterpret_cast<const char*>(b), sizeof(T));
  }
};

std::string header(const char* format, const char* vertex_properties, int vertices, int faces)
{
  return std::string("ply\nformat ") + format + " 1.0\nelement vertex " + std::to_string(vertices) + "\n" +
         vertex_properties + "element face " + std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

void write(const std::string& dir, const std::string& file, const std::string& bytes)
{
  std::ofstream out(dir + "/" + file, std::ios::binary);
  out << bytes;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2) {
    std::fprintf(stderr, "usage: make_binary_seeds DIRECTORY\n");
    return 2;
  }
  const std::string dir = argv[1];
  const float square[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5f}, {0, 1, -2.25f}};
  for(int big = 0; big < 2; ++big) {
    const char* format = big ? "binary_big_endian" : "binary_little_endian";
    const std::string suffix = big ? "_be.ply" : "_le.ply";

    Writer f{header(format, "property float x\nproperty float y\nproperty float z\n", 4, 2), big != 0};
    for(const auto& p : square)
      for(float c : p) f.put(c);
    for(int t = 0; t < 2; ++t) {
      f.put(std::uint8_t(3));
      f.put(std::int32_t(0));
      f.put(std::int32_t(1 + t));
      f.put(std::int32_t(2 + t));
    }
    write(dir, "float" + suffix, f.bytes);

    Writer d{header(format, "property double x\nproperty uchar red\nproperty double y\nproperty double z\n", 2, 0),
             big != 0};
    d.put(1.5); d.put(std::uint8_t(200)); d.put(-3.0); d.put(1e-300);
    d.put(0.0); d.put(std::uint8_t(7)); d.put(2.0); d.put(4.0);
    write(dir, "double" + suffix, d.bytes);

    Writer i{header(format, "property short x\nproperty int y\nproperty uint z\n", 2, 1), big != 0};
    i.put(std::int16_t(-300)); i.put(std::int32_t(70000)); i.put(std::uint32_t(4000000000u));
    i.put(std::int16_t(1)); i.put(std::int32_t(-1)); i.put(std::uint32_t(2));
    i.put(std::uint8_t(2)); i.put(std::int32_t(0)); i.put(std::int32_t(1));
    write(dir, "integer" + suffix, i.bytes);
  }

  // Two binary files the reader once got wrong: an element without records or properties before
  // the vertices (its record size, 0, was divided by), and a header of lines ended by CR alone
  // whose body starts with the byte LF (taken for the end of a CRLF).
  Writer e{"ply\nformat binary_little_endian 1.0\nelement empty 0\nelement vertex 1\nproperty float x\n"
           "property float y\nproperty float z\nend_header\n", false};
  e.put(1.0f); e.put(2.0f); e.put(3.0f);
  write(dir, "empty_element_le.ply", e.bytes);
  Writer c{"ply\rformat binary_little_endian 1.0\relement vertex 1\rproperty uchar red\rproperty float x\r"
           "property float y\rproperty float z\rend_header\r", false};
  c.put(std::uint8_t('\n')); c.put(1.0f); c.put(2.0f); c.put(3.0f);
  write(dir, "cr_header_le.ply", c.bytes);
  return 0;
}
