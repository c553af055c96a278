// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_WRITE_GLB_H
#define CGAL_RICCI_FLOW_IO_WRITE_GLB_H

/// \file write_glb.h
/// glTF 2.0 binary files (.glb) of a triangle mesh with texture coordinates, vertex colours, an
/// embedded PNG texture, and flows or deformations as animations: every frame's shape and
/// colours a morph target, played by a weights animation.

#include <CGAL/Ricci_flow/Image.h>
#include <CGAL/Ricci_flow/Status.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/*!
\ingroup PkgRicciFlowRef
What `write_glb()` writes: one mesh, optionally animated.

Frame 0 is the mesh itself (`positions`, `colors`). With `frame_positions` and/or `frame_colors`
(each empty, or one entry per frame, frame 0 included, each with one value per vertex) frames
1 .. n-1 become morph targets (their differences to frame 0) and an animation `flow` moves the
morph weights from frame to frame, `seconds_per_frame` apart, linearly in between (a viewer
shows the frames and blends between them), then holds the last frame.
*/
struct Glb_mesh
{
  std::string name = "mesh";                                  ///< the node's and mesh's name
  std::vector<std::array<double, 3> > positions;              ///< per vertex
  std::vector<std::array<std::size_t, 3> > triangles;         ///< counter-clockwise, indices into `positions`
  std::vector<std::array<double, 2> > uvs;                    ///< per vertex, OBJ convention (v up); empty: none
  std::vector<Rgb8> colors;                                   ///< per vertex (sRGB); empty: none
  std::vector<std::vector<std::array<double, 3> > > frame_positions; ///< per frame, per vertex; empty: the shape does not move
  std::vector<std::vector<Rgb8> > frame_colors;               ///< per frame, per vertex; empty: the colours do not change
  double seconds_per_frame = 0.5;                             ///< the animation's time step
  std::vector<unsigned char> texture_png;                     ///< an encoded PNG (`encode_png()`), the base colour texture over `uvs`; empty: none
  /// polylines drawn with the mesh (equipotential and gradient lines on the surface), each with
  /// its colour: a second node whose mesh is one primitive of `LINES`; not animated
  std::vector<std::pair<std::vector<std::array<double, 3> >, Rgb8> > polylines;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

class Glb_builder
{
public:
  std::vector<unsigned char> bin;
  std::string views, accessors;
  int view_count = 0, accessor_count = 0;

  int add_view(const void* data, std::size_t n, int target)
  {
    while(bin.size() % 4 != 0) bin.push_back(0);
    const std::size_t offset = bin.size();
    const unsigned char* p = static_cast<const unsigned char*>(data);
    bin.insert(bin.end(), p, p + n);
    if(view_count) views += ",";
    views += "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" + std::to_string(n);
    if(target) views += ",\"target\":" + std::to_string(target);
    views += "}";
    return view_count++;
  }
  /// float accessor of `count` elements of `components` floats, with min and max when asked
  int add_floats(const std::vector<float>& v, int components, const char* type, bool bounds, int target)
  {
    const int view = add_view(v.data(), v.size() * sizeof(float), target);
    const std::size_t count = v.size() / std::size_t(components);
    if(accessor_count) accessors += ",";
    accessors += "{\"bufferView\":" + std::to_string(view) + ",\"componentType\":5126,\"count\":" + std::to_string(count) +
                 ",\"type\":\"" + type + "\"";
    if(bounds && count > 0) {
      std::vector<float> lo(v.begin(), v.begin() + components), hi = lo;
      for(std::size_t i = 0; i < count; ++i)
        for(int c = 0; c < components; ++c) {
          lo[std::size_t(c)] = (std::min)(lo[std::size_t(c)], v[i * std::size_t(components) + std::size_t(c)]);
          hi[std::size_t(c)] = (std::max)(hi[std::size_t(c)], v[i * std::size_t(components) + std::size_t(c)]);
        }
      accessors += ",\"min\":" + list(lo) + ",\"max\":" + list(hi);
    }
    accessors += "}";
    return accessor_count++;
  }
  int add_indices(const std::vector<std::uint32_t>& v, std::uint32_t max_index)
  {
    const int view = add_view(v.data(), v.size() * 4, 34963);
    if(accessor_count) accessors += ",";
    accessors += "{\"bufferView\":" + std::to_string(view) + ",\"componentType\":5125,\"count\":" + std::to_string(v.size()) +
                 ",\"type\":\"SCALAR\",\"min\":[0],\"max\":[" + std::to_string(max_index) + "]}";
    return accessor_count++;
  }
  static std::string number(double x)
  {
    if(!std::isfinite(x)) x = 0;
    char b[40];
    std::snprintf(b, sizeof b, "%.9g", x);
    return b;
  }
  static std::string list(const std::vector<float>& v)
  {
    std::string s = "[";
    for(std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + number(double(v[i]));
    return s + "]";
  }
  static std::string quoted(const std::string& s)
  {
    std::string o = "\"";
    for(char c : s) {
      if(c == '"' || c == '\\') { o += '\\'; o += c; }
      else if((unsigned char)(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", unsigned(c)); o += b; }
      else o += c;
    }
    return o + "\"";
  }
};

/// the linear value of an sRGB channel (glTF vertex colours are linear)
inline float srgb_to_linear(unsigned char c)
{
  const double x = double(c) / 255.0;
  return float(x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4));
}

inline void put_u32(std::vector<unsigned char>& out, std::uint32_t x)
{
  for(int i = 0; i < 4; ++i) out.push_back((unsigned char)((x >> (8 * i)) & 0xffu));
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgRicciFlowRef
encodes `mesh` as a glTF 2.0 binary (GLB) into `out`: one scene, one node, one mesh of one
triangle primitive with `POSITION`, `TEXCOORD_0` (v flipped to glTF's convention), `COLOR_0`
(linear RGB) and 32-bit indices, a double-sided material (metallic 0, with the embedded PNG as
its base colour texture), and the morph targets and `flow` animation of the frames. Floats are
single precision, as glTF requires.

\returns `Status::OK`, or `Status::INVALID_PARAMETER` if a size does not match (`out` is then empty)
*/
inline Status encode_glb(const Glb_mesh& mesh, std::vector<unsigned char>& out)
{
  typedef internal::Glb_builder B;
  out.clear();
  const std::size_t n = mesh.positions.size();
  if(n == 0 || n > 0xffffffffu) return Status::INVALID_PARAMETER;
  if((!mesh.uvs.empty() && mesh.uvs.size() != n) || (!mesh.colors.empty() && mesh.colors.size() != n)) return Status::INVALID_PARAMETER;
  const std::size_t frames = (std::max)(mesh.frame_positions.size(), mesh.frame_colors.size());
  if((!mesh.frame_positions.empty() && mesh.frame_positions.size() != frames) ||
     (!mesh.frame_colors.empty() && mesh.frame_colors.size() != frames)) return Status::INVALID_PARAMETER;
  for(const auto& f : mesh.frame_positions) if(f.size() != n) return Status::INVALID_PARAMETER;
  for(const auto& f : mesh.frame_colors) if(f.size() != n) return Status::INVALID_PARAMETER;
  for(const auto& t : mesh.triangles) for(std::size_t v : t) if(v >= n) return Status::INVALID_PARAMETER;
  if(!(mesh.seconds_per_frame > 0)) return Status::INVALID_PARAMETER;
  const bool animated = frames >= 2;
  const std::vector<std::array<double, 3> >& base_p = mesh.frame_positions.empty() ? mesh.positions : mesh.frame_positions[0];
  const std::vector<Rgb8>& base_c = mesh.frame_colors.empty() ? mesh.colors : mesh.frame_colors[0];

  B b;
  std::vector<float> f;
  f.reserve(3 * n);
  for(const auto& p : base_p) for(double x : p) f.push_back(float(x));
  const int position = b.add_floats(f, 3, "VEC3", true, 34962);
  int texcoord = -1, color = -1;
  if(!mesh.uvs.empty()) {
    f.clear();
    for(const auto& t : mesh.uvs) { f.push_back(float(t[0])); f.push_back(float(1 - t[1])); }
    texcoord = b.add_floats(f, 2, "VEC2", false, 34962);
  }
  if(!base_c.empty()) {
    f.clear();
    for(const auto& c : base_c) for(unsigned char x : c) f.push_back(internal::srgb_to_linear(x));
    color = b.add_floats(f, 3, "VEC3", false, 34962);
  }
  std::vector<std::uint32_t> idx;
  idx.reserve(3 * mesh.triangles.size());
  for(const auto& t : mesh.triangles) for(std::size_t v : t) idx.push_back(std::uint32_t(v));
  const int indices = b.add_indices(idx, std::uint32_t(n - 1));
  // morph targets: frames 1 .. frames-1 as differences to frame 0
  std::string targets;
  if(animated)
    for(std::size_t k = 1; k < frames; ++k) {
      std::string t;
      if(!mesh.frame_positions.empty()) {
        f.clear();
        for(std::size_t v = 0; v < n; ++v)
          for(int c = 0; c < 3; ++c) f.push_back(float(mesh.frame_positions[k][v][std::size_t(c)] - base_p[v][std::size_t(c)]));
        t += "\"POSITION\":" + std::to_string(b.add_floats(f, 3, "VEC3", true, 34962));
      }
      if(!mesh.frame_colors.empty() && color >= 0) {
        f.clear();
        for(std::size_t v = 0; v < n; ++v)
          for(int c = 0; c < 3; ++c)
            f.push_back(internal::srgb_to_linear(mesh.frame_colors[k][v][std::size_t(c)]) -
                        internal::srgb_to_linear(base_c[v][std::size_t(c)]));
        t += std::string(t.empty() ? "" : ",") + "\"COLOR_0\":" + std::to_string(b.add_floats(f, 3, "VEC3", false, 34962));
      }
      targets += std::string(k > 1 ? "," : "") + "{" + t + "}";
    }
  int times = -1, weights = -1;
  if(animated) {
    // keyframe k at k * dt: frame k's weight 1, the others 0
    f.clear();
    for(std::size_t k = 0; k < frames; ++k) f.push_back(float(double(k) * mesh.seconds_per_frame));
    times = b.add_floats(f, 1, "SCALAR", true, 0);
    f.assign(frames * (frames - 1), 0.f);
    for(std::size_t k = 1; k < frames; ++k) f[k * (frames - 1) + (k - 1)] = 1.f;
    weights = b.add_floats(f, 1, "SCALAR", false, 0);
  }
  int line_position = -1, line_color = -1;
  {
    std::vector<float> lp, lc;
    for(const auto& pl : mesh.polylines)
      for(std::size_t i = 0; i + 1 < pl.first.size(); ++i)
        for(std::size_t e = i; e <= i + 1; ++e) {
          for(int c = 0; c < 3; ++c) { lp.push_back(float(pl.first[e][std::size_t(c)])); lc.push_back(internal::srgb_to_linear(pl.second[std::size_t(c)])); }
        }
    if(!lp.empty()) {
      line_position = b.add_floats(lp, 3, "VEC3", true, 34962);
      line_color = b.add_floats(lc, 3, "VEC3", false, 34962);
    }
  }
  int image_view = -1;
  if(!mesh.texture_png.empty()) image_view = b.add_view(mesh.texture_png.data(), mesh.texture_png.size(), 0);
  while(b.bin.size() % 4 != 0) b.bin.push_back(0);

  const bool lines = line_position >= 0;
  std::string j = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"CGAL Ricci_flow\"},\"scene\":0,\"scenes\":[{\"nodes\":[0";
  j += lines ? ",1]}]," : "]}],";
  j += "\"nodes\":[{\"mesh\":0,\"name\":" + B::quoted(mesh.name) + "}";
  if(lines) j += ",{\"mesh\":1,\"name\":\"lines\"}";
  j += "],";
  j += "\"meshes\":[{\"name\":" + B::quoted(mesh.name) + ",\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position);
  if(texcoord >= 0) j += ",\"TEXCOORD_0\":" + std::to_string(texcoord);
  if(color >= 0) j += ",\"COLOR_0\":" + std::to_string(color);
  j += "},\"indices\":" + std::to_string(indices) + ",\"material\":0,\"mode\":4";
  if(animated) j += ",\"targets\":[" + targets + "]";
  j += "}]";
  if(animated) {
    j += ",\"weights\":[";
    for(std::size_t k = 1; k < frames; ++k) j += k > 1 ? ",0" : "0";
    j += "]";
  }
  j += "}";
  if(lines)
    j += ",{\"name\":\"lines\",\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(line_position) +
         ",\"COLOR_0\":" + std::to_string(line_color) + "},\"material\":1,\"mode\":1}]}";
  j += "],";
  j += "\"materials\":[{\"name\":\"surface\",\"doubleSided\":true,\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,1],"
       "\"metallicFactor\":0,\"roughnessFactor\":0.8";
  if(image_view >= 0) j += ",\"baseColorTexture\":{\"index\":0}";
  j += "}}";
  if(lines) j += ",{\"name\":\"lines\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,1,1,1],\"metallicFactor\":0,\"roughnessFactor\":1}}";
  j += "],";
  if(image_view >= 0)
    j += "\"samplers\":[{\"magFilter\":9729,\"minFilter\":9729,\"wrapS\":33071,\"wrapT\":33071}],"
         "\"textures\":[{\"sampler\":0,\"source\":0}],"
         "\"images\":[{\"bufferView\":" + std::to_string(image_view) + ",\"mimeType\":\"image/png\"}],";
  if(animated)
    j += "\"animations\":[{\"name\":\"flow\",\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"weights\"}}],"
         "\"samplers\":[{\"input\":" + std::to_string(times) + ",\"output\":" + std::to_string(weights) +
         ",\"interpolation\":\"LINEAR\"}]}],";
  j += "\"accessors\":[" + b.accessors + "],\"bufferViews\":[" + b.views + "],";
  j += "\"buffers\":[{\"byteLength\":" + std::to_string(b.bin.size()) + "}]}";
  while(j.size() % 4 != 0) j += ' ';

  const std::size_t total = 12 + 8 + j.size() + 8 + b.bin.size();
  if(total > 0xffffffffu) return Status::INVALID_PARAMETER;
  out.reserve(total);
  internal::put_u32(out, 0x46546C67u); // "glTF"
  internal::put_u32(out, 2);
  internal::put_u32(out, std::uint32_t(total));
  internal::put_u32(out, std::uint32_t(j.size()));
  internal::put_u32(out, 0x4E4F534Au); // "JSON"
  out.insert(out.end(), j.begin(), j.end());
  internal::put_u32(out, std::uint32_t(b.bin.size()));
  internal::put_u32(out, 0x004E4942u); // "BIN"
  out.insert(out.end(), b.bin.begin(), b.bin.end());
  return Status::OK;
}

/*!
\ingroup PkgRicciFlowRef
writes `mesh` as a glTF 2.0 binary file (see `encode_glb()`).
\returns `Status::OK`, `Status::INVALID_PARAMETER`, or `Status::FILE_NOT_WRITABLE` (an incomplete
file is removed)
*/
inline Status write_glb(const std::string& filename, const Glb_mesh& mesh)
{
  std::vector<unsigned char> bytes;
  const Status s = encode_glb(mesh, bytes);
  if(s != Status::OK) return s;
  std::FILE* file = std::fopen(filename.c_str(), "wb");
  if(file == nullptr) return Status::FILE_NOT_WRITABLE;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  if(std::fclose(file) != 0 || !ok) { std::remove(filename.c_str()); return Status::FILE_NOT_WRITABLE; }
  return Status::OK;
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_WRITE_GLB_H
