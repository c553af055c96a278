// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_WRITE_TEXTURED_OBJ_H
#define CGAL_RICCI_FLOW_IO_WRITE_TEXTURED_OBJ_H

/// \file write_textured_obj.h
/// Writing a triangle mesh with texture coordinates (for example a conformal map) as Wavefront OBJ.

#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/internal/extended_precision.h>

#include <CGAL/assertions.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

/// A buffered output file that remembers whether any write failed.
class Obj_output
{
public:
  /// Opens `filename` for writing (binary mode, so lines end in `\n` on every platform).
  explicit Obj_output(const std::string& filename)
    : f_(std::fopen(filename.c_str(), "wb"))
  {
    buffer_.reserve(1u << 16);
  }

  ~Obj_output()
  {
    if(f_ != nullptr)
      std::fclose(f_);
  }

  Obj_output(const Obj_output&) = delete;
  Obj_output& operator=(const Obj_output&) = delete;

  /// True if the file is open and no write failed so far.
  bool good() const { return f_ != nullptr && ok_; }

  /// Appends `s`.
  void put(const char* s, std::size_t n)
  {
    buffer_.append(s, n);
    if(buffer_.size() >= (1u << 16))
      flush();
  }

  /// Appends `s`.
  void put(const std::string& s) { put(s.data(), s.size()); }

  /// Appends one character.
  void put(char c) { put(&c, 1); }

  /// Appends `x` with the shortest decimal representation that reads back to the same double;
  /// a non-finite value is written as `0`.
  void put_double(double x)
  {
    if(!std::isfinite(x))
      x = 0;
    char buf[64];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), x);
    if(r.ec == std::errc())
      put(buf, static_cast<std::size_t>(r.ptr - buf));
    else
      ok_ = false;
  }

  /// Appends the unsigned integer `i`.
  void put_index(std::size_t i)
  {
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), i);
    put(buf, static_cast<std::size_t>(r.ptr - buf));
  }

  /// Writes the buffer to the file.
  void flush()
  {
    if(f_ != nullptr && !buffer_.empty())
    {
      if(std::fwrite(buffer_.data(), 1, buffer_.size(), f_) != buffer_.size())
        ok_ = false;
    }
    buffer_.clear();
  }

  /// Flushes and closes the file; false if anything failed.
  bool close()
  {
    flush();
    if(f_ == nullptr)
      return false;
    const bool closed = (std::fclose(f_) == 0);
    f_ = nullptr;
    return ok_ && closed;
  }

private:
  std::FILE* f_;
  std::string buffer_;
  bool ok_ = true;
};

} // namespace internal
/// \endcond

/*!
\ingroup PkgRicciFlowRef
The material of an OBJ file: its `mtllib` (the MTL file's name, relative to the OBJ file) and the
`usemtl` name of all its faces (see `write_mtl()`).
*/
struct Obj_material
{
  std::string library; ///< the MTL file, as the OBJ file names it (relative to the OBJ's directory)
  std::string name;    ///< the material's name in it
};

/*!
\ingroup PkgRicciFlowRef

writes a triangle mesh with texture coordinates as a Wavefront OBJ file.

The file holds, in this order: each line of `header_comment` as a `# ` comment line (nothing if it
is empty), with `material` its `mtllib` and `usemtl` lines, one `v x y z` line per point in order, one `vt u v` line per texture coordinate in
order, and one `f a/ta b/tb c/tc` line per triangle, with 1-based indices (`a b c` from
`triangles[i]`, `ta tb tc` from `triangle_uv_indices[i]`). If `triangle_uv_indices` is empty, the
faces are written without texture indices (`f a b c`).

Numbers are written with the shortest decimal representation that reads back to the same
`double` (full round-trip precision, locale-independent). A non-finite value is written as `0`,
never as `nan` or `inf`.

\pre `triangle_uv_indices` is empty or has the size of `triangles`; every index in `triangles` is
     smaller than `points.size()` and every index in `triangle_uv_indices` smaller than `uvs.size()`.

\param filename the file to write (created or overwritten)
\param points the vertex positions
\param triangles the triangles, as 0-based indices into `points`
\param uvs the texture coordinates
\param triangle_uv_indices per triangle, 0-based indices into `uvs` for its three corners
\param header_comment text for the comment lines at the top of the file (may contain newlines)
\param uvs_low if given (one pair per texture coordinate): the texture coordinate is the exact
       sum `uvs[i] + (*uvs_low)[i]` (a binary128 layout, `Parameterization_result::corner_uv_low`),
       written with 36 significant digits wherever the second double is not 0; a reader in double
       gets the nearest double, `uvs[i]`
\param material if given, the material of every face (a texture image through `write_mtl()`)

\returns `Status::OK`, or `Status::FILE_NOT_WRITABLE` if the file cannot be created or written (an
         incomplete file is then removed).
*/
inline Status write_textured_obj(const std::string& filename,
                                 const std::vector<std::array<double, 3> >& points,
                                 const std::vector<std::array<std::size_t, 3> >& triangles,
                                 const std::vector<std::array<double, 2> >& uvs,
                                 const std::vector<std::array<std::size_t, 3> >& triangle_uv_indices,
                                 const std::string& header_comment = "",
                                 const std::vector<std::array<double, 2> >* uvs_low = nullptr,
                                 const Obj_material* material = nullptr)
{
  CGAL_precondition(uvs_low == nullptr || uvs_low->size() == uvs.size());
  CGAL_precondition(triangle_uv_indices.empty() || triangle_uv_indices.size() == triangles.size());

  internal::Obj_output out(filename);
  if(!out.good())
    return Status::FILE_NOT_WRITABLE;

  if(!header_comment.empty())
  {
    std::size_t start = 0;
    for(;;)
    {
      std::size_t stop = header_comment.find('\n', start);
      const bool last = (stop == std::string::npos);
      if(last)
        stop = header_comment.size();
      std::string line = header_comment.substr(start, stop - start);
      if(!line.empty() && line.back() == '\r')
        line.pop_back();
      out.put(line.empty() ? "#" : "# ");
      out.put(line);
      out.put('\n');
      if(last || stop + 1 == header_comment.size())
        break;
      start = stop + 1;
    }
  }

  if(material != nullptr)
  {
    out.put("mtllib " + material->library + "\n");
    out.put("usemtl " + material->name + "\n");
  }
  for(const std::array<double, 3>& p : points)
  {
    out.put("v ", 2);
    out.put_double(p[0]);
    out.put(' ');
    out.put_double(p[1]);
    out.put(' ');
    out.put_double(p[2]);
    out.put('\n');
  }
  for(std::size_t i = 0; i < uvs.size(); ++i)
  {
    out.put("vt ", 3);
    for(int k = 0; k < 2; ++k)
    {
      if(k == 1)
        out.put(' ');
      const double lo = uvs_low ? (*uvs_low)[i][k] : 0.0;
      if(lo != 0 && std::isfinite(lo) && std::isfinite(uvs[i][k]))
        out.put(Ricci_flow::internal::to_decimal_string(Ricci_flow::internal::Quad(uvs[i][k]) + Ricci_flow::internal::Quad(lo)));
      else
        out.put_double(uvs[i][k]);
    }
    out.put('\n');
  }
  const bool textured = !triangle_uv_indices.empty();
  for(std::size_t i = 0; i < triangles.size(); ++i)
  {
    out.put('f');
    for(std::size_t k = 0; k < 3; ++k)
    {
      CGAL_precondition(triangles[i][k] < points.size());
      out.put(' ');
      out.put_index(triangles[i][k] + 1);
      if(textured)
      {
        CGAL_precondition(triangle_uv_indices[i][k] < uvs.size());
        out.put('/');
        out.put_index(triangle_uv_indices[i][k] + 1);
      }
    }
    out.put('\n');
  }

  if(!out.close())
  {
    std::remove(filename.c_str());
    return Status::FILE_NOT_WRITABLE;
  }
  return Status::OK;
}

/*!
\ingroup PkgRicciFlowRef

writes a triangle mesh with one texture coordinate per vertex as a Wavefront OBJ file: the same as
the function above with `uvs = vertex_uvs`, `triangle_uv_indices = triangles` and `uvs_low =
vertex_uvs_low`, so faces are written as `f a/a b/b c/c`.

\pre `vertex_uvs.size() == points.size()`

\returns `Status::OK`, or `Status::FILE_NOT_WRITABLE` if the file cannot be created or written.
*/
inline Status write_textured_obj(const std::string& filename,
                                 const std::vector<std::array<double, 3> >& points,
                                 const std::vector<std::array<std::size_t, 3> >& triangles,
                                 const std::vector<std::array<double, 2> >& vertex_uvs,
                                 const std::string& header_comment = "",
                                 const std::vector<std::array<double, 2> >* vertex_uvs_low = nullptr,
                                 const Obj_material* material = nullptr)
{
  CGAL_precondition(vertex_uvs.size() == points.size());
  return write_textured_obj(filename, points, triangles, vertex_uvs, triangles, header_comment, vertex_uvs_low, material);
}

/*!
\ingroup PkgRicciFlowRef

writes a Wavefront MTL file with the one material `material_name`: white diffuse colour, no
specular highlight, and, if `texture_file` is not empty, the diffuse texture `map_Kd
texture_file` (a path relative to the MTL file), so that a viewer shows the texture on the faces
of an OBJ file that names the material (`Obj_material`).

\returns `Status::OK`, or `Status::FILE_NOT_WRITABLE`
*/
inline Status write_mtl(const std::string& filename, const std::string& material_name, const std::string& texture_file,
                        const std::string& header_comment = "")
{
  internal::Obj_output out(filename);
  if(!out.good())
    return Status::FILE_NOT_WRITABLE;
  if(!header_comment.empty())
    out.put("# " + header_comment.substr(0, header_comment.find('\n')) + "\n");
  out.put("newmtl " + material_name + "\n");
  out.put("Ka 1 1 1\nKd 1 1 1\nKs 0 0 0\nNs 1\nd 1\nillum 1\n");
  if(!texture_file.empty())
    out.put("map_Kd " + texture_file + "\n");
  if(!out.close())
  {
    std::remove(filename.c_str());
    return Status::FILE_NOT_WRITABLE;
  }
  return Status::OK;
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_WRITE_TEXTURED_OBJ_H
