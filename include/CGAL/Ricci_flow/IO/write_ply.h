// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_WRITE_PLY_H
#define CGAL_RICCI_FLOW_IO_WRITE_PLY_H

/// \file write_ply.h
/// PLY files of a triangle mesh with per-vertex colours and scalar properties (the curvature of
/// a flow's frame, a potential, a conformal factor), which MeshLab, ParaView and Blender show.

#include <CGAL/Ricci_flow/Image.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/*!
\ingroup PkgRicciFlowRef
A scalar property of every vertex of a PLY file, written as a `double` property named `name`.
*/
struct Ply_vertex_property
{
  std::string name;           ///< the property's name (letters, digits and underscores)
  std::vector<double> values; ///< one value per point
};

/*!
\ingroup PkgRicciFlowRef
writes a triangle mesh as a PLY file: per vertex `x y z` (double), then `red green blue` (uchar)
if `colors` is not empty, then every property of `properties` (double); per face the
`vertex_indices` list (uchar count, int indices). `binary` writes `binary_little_endian 1.0`,
otherwise `ascii 1.0` (numbers in the shortest form that reads back to the same double); each
line of `comment` becomes a `comment` line of the header.

\pre `colors` is empty or has one colour per point; every property has one value per point and a
name that is not empty; every index is smaller than `points.size()`.
\returns `Status::OK`, `Status::INVALID_PARAMETER` if a precondition fails (nothing is written),
or `Status::FILE_NOT_WRITABLE` (an incomplete file is removed)
*/
inline Status write_ply(const std::string& filename, const std::vector<std::array<double, 3> >& points,
                        const std::vector<std::array<std::size_t, 3> >& triangles, const std::vector<Rgb8>& colors,
                        const std::vector<Ply_vertex_property>& properties = std::vector<Ply_vertex_property>(),
                        bool binary = true, const std::string& comment = "")
{
  if(!colors.empty() && colors.size() != points.size()) return Status::INVALID_PARAMETER;
  for(const Ply_vertex_property& p : properties) {
    if(p.values.size() != points.size() || p.name.empty()) return Status::INVALID_PARAMETER;
    for(char ch : p.name)
      if(!((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_')) return Status::INVALID_PARAMETER;
  }
  for(const auto& t : triangles)
    for(std::size_t v : t) if(v >= points.size() || v > 0x7fffffffu) return Status::INVALID_PARAMETER;
  internal::Obj_output out(filename);
  if(!out.good()) return Status::FILE_NOT_WRITABLE;
  out.put("ply\n");
  out.put(binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n");
  std::size_t start = 0;
  while(!comment.empty() && start <= comment.size()) {
    std::size_t stop = comment.find('\n', start);
    if(stop == std::string::npos) stop = comment.size();
    out.put("comment " + comment.substr(start, stop - start) + "\n");
    start = stop + 1;
  }
  out.put("element vertex " + std::to_string(points.size()) + "\n");
  out.put("property double x\nproperty double y\nproperty double z\n");
  if(!colors.empty()) out.put("property uchar red\nproperty uchar green\nproperty uchar blue\n");
  for(const Ply_vertex_property& p : properties) out.put("property double " + p.name + "\n");
  out.put("element face " + std::to_string(triangles.size()) + "\n");
  out.put("property list uchar int vertex_indices\nend_header\n");
  auto put_le = [&](const void* p, std::size_t n) {
    // little-endian bytes of an object of n bytes
    const unsigned char* b = static_cast<const unsigned char*>(p);
    const std::uint16_t probe = 1;
    const bool little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    char tmp[8];
    for(std::size_t i = 0; i < n; ++i) tmp[i] = char(little ? b[i] : b[n - 1 - i]);
    out.put(tmp, n);
  };
  for(std::size_t i = 0; i < points.size(); ++i) {
    for(int k = 0; k < 3; ++k) {
      if(binary) put_le(&points[i][std::size_t(k)], 8);
      else { if(k) out.put(' '); out.put_double(points[i][std::size_t(k)]); }
    }
    if(!colors.empty())
      for(int k = 0; k < 3; ++k) {
        if(binary) out.put(char(colors[i][std::size_t(k)]));
        else { out.put(' '); out.put_index(colors[i][std::size_t(k)]); }
      }
    for(const Ply_vertex_property& p : properties) {
      if(binary) put_le(&p.values[i], 8);
      else { out.put(' '); out.put_double(p.values[i]); }
    }
    if(!binary) out.put('\n');
  }
  for(const auto& t : triangles) {
    if(binary) {
      out.put(char(3));
      for(std::size_t v : t) { const std::int32_t x = std::int32_t(v); put_le(&x, 4); }
    } else {
      out.put('3');
      for(std::size_t v : t) { out.put(' '); out.put_index(v); }
      out.put('\n');
    }
  }
  if(!out.close()) { std::remove(filename.c_str()); return Status::FILE_NOT_WRITABLE; }
  return Status::OK;
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_WRITE_PLY_H
