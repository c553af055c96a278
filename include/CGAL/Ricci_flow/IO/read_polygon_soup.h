// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_READ_POLYGON_SOUP_H
#define CGAL_RICCI_FLOW_IO_READ_POLYGON_SOUP_H

/// \file read_polygon_soup.h
/// Reading OFF (ASCII and binary), OBJ, PLY (ASCII and binary) and STL (ASCII and binary) files,
/// optionally gzip-compressed, into a `Polygon_soup`, exactly as stored. Other formats
/// are `Status::UNSUPPORTED_FILE_FORMAT`; the `ricci_flow` program then tries CGAL's reader
/// (`CGAL::IO::read_polygon_soup()`, which adds GOCAD `.ts`). The formats are parsed by the
/// buffer readers of `read_off.h`, `read_obj.h`, `read_ply.h` and `read_stl.h`, which this header
/// includes and which can be used on their own (without zlib).
///
/// Link note: `.gz` support uses zlib (`gzopen()`, `gzread()`), so a program that includes this
/// header must link zlib (in CMake: `target_link_libraries(prog PRIVATE ZLIB::ZLIB)` after
/// `find_package(ZLIB REQUIRED)`). Define `CGAL_RICCI_FLOW_NO_ZLIB` before including this header
/// to build without zlib; `.gz` files are then reported as `Status::UNSUPPORTED_FILE_FORMAT`.
///
/// Implementation note: the four formats are parsed by small strict parsers and not by
/// `CGAL::IO::read_OFF()` / `read_OBJ()` / `read_PLY()` / `read_STL()`, because in CGAL 5.5.1
/// those readers (tested) reject out-of-range face indices (OFF, OBJ) instead of keeping them,
/// cannot read `nan` or `inf` coordinates (OFF, ASCII PLY, ASCII STL), mis-read OBJ face entries
/// separated by tabs, reject OBJ files with `l` lines or without faces, reject PLY index lists
/// other than 32-bit ones and then print to `std::cerr` even when not verbose, and accept a
/// truncated ASCII STL file. The file is read into memory (decompressed for `.gz`) and parsed
/// from there, without `std::istream` and independently of the C locale.

#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/IO/internal/text_cursor.h>
#include <CGAL/Ricci_flow/IO/read_obj.h>
#include <CGAL/Ricci_flow/IO/read_off.h>
#include <CGAL/Ricci_flow/IO/read_ply.h>
#include <CGAL/Ricci_flow/IO/read_stl.h>

#ifndef CGAL_RICCI_FLOW_NO_ZLIB
#include <zlib.h> // link zlib (ZLIB::ZLIB)
#endif

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

/// Supported file formats.
enum class Mesh_format { UNKNOWN, OFF, OBJ, PLY, STL };

/// ASCII lower case of `s`.
inline std::string to_lower(std::string s)
{
  for(char& c : s)
    if(c >= 'A' && c <= 'Z')
      c = static_cast<char>(c - 'A' + 'a');
  return s;
}

/// Format from the file name (case-insensitive), with `gz` set if it ends in `.gz`.
inline Mesh_format format_from_filename(const std::string& filename, bool& gz, std::string& ext)
{
  std::string name = filename;
  const std::size_t slash = name.find_last_of("/\\");
  if(slash != std::string::npos)
    name = name.substr(slash + 1);
  name = to_lower(name);
  gz = false;
  std::size_t dot = name.rfind('.');
  if(dot != std::string::npos && name.substr(dot) == ".gz")
  {
    gz = true;
    name = name.substr(0, dot);
    dot = name.rfind('.');
  }
  ext = (dot == std::string::npos) ? std::string() : name.substr(dot);
  if(ext == ".off") return Mesh_format::OFF;
  if(ext == ".obj") return Mesh_format::OBJ;
  if(ext == ".ply") return Mesh_format::PLY;
  if(ext == ".stl") return Mesh_format::STL;
  return Mesh_format::UNKNOWN;
}

/// Reads the whole file (decompressing it if `gz`) into `out`.
inline Status read_file_contents(const std::string& filename, bool gz, std::string& out,
                                 std::string* detail)
{
  out.clear();
  if(gz)
  {
#ifndef CGAL_RICCI_FLOW_NO_ZLIB
    errno = 0;
    gzFile f = gzopen(filename.c_str(), "rb");
    if(f == nullptr)
      return fail(Status::FILE_NOT_READABLE, detail,
                  "cannot open file" + (errno != 0 ? ": " + std::string(std::strerror(errno)) : std::string()));
    gzbuffer(f, 1u << 17);
    std::vector<char> buf(1u << 20);
    for(;;)
    {
      const int n = gzread(f, buf.data(), static_cast<unsigned int>(buf.size()));
      if(n < 0)
      {
        int errnum = 0;
        const char* msg = gzerror(f, &errnum);
        const std::string m = (msg != nullptr) ? std::string(msg) : std::string("read error");
        gzclose_r(f);
        out.clear();
        if(errnum == Z_ERRNO)
          return fail(Status::FILE_NOT_READABLE, detail, "cannot read file: " + m);
        return fail(Status::FILE_PARSE_ERROR, detail, "gzip: " + m);
      }
      if(n == 0)
        break;
      out.append(buf.data(), static_cast<std::size_t>(n));
    }
    int errnum = 0;
    const char* msg = gzerror(f, &errnum);
    const std::string m = (msg != nullptr) ? std::string(msg) : std::string();
    gzclose_r(f);
    if(errnum != Z_OK && errnum != Z_STREAM_END)
    {
      out.clear();
      return fail(Status::FILE_PARSE_ERROR, detail, "gzip: " + m);
    }
    return Status::OK;
#else
    return fail(Status::UNSUPPORTED_FILE_FORMAT, detail, "built without zlib (CGAL_RICCI_FLOW_NO_ZLIB): cannot read .gz files");
#endif
  }

  errno = 0;
  std::FILE* f = std::fopen(filename.c_str(), "rb");
  if(f == nullptr)
    return fail(Status::FILE_NOT_READABLE, detail,
                "cannot open file" + (errno != 0 ? ": " + std::string(std::strerror(errno)) : std::string()));
  std::vector<char> buf(1u << 20);
  for(;;)
  {
    const std::size_t n = std::fread(buf.data(), 1, buf.size(), f);
    out.append(buf.data(), n);
    if(n < buf.size())
      break;
  }
  const bool error = (std::ferror(f) != 0);
  const int err = errno;
  std::fclose(f);
  if(error)
  {
    out.clear();
    return fail(Status::FILE_NOT_READABLE, detail,
                "cannot read file" + (err != 0 ? ": " + std::string(std::strerror(err)) : std::string()));
  }
  return Status::OK;
}
} // namespace internal
/// \endcond

/*!
\ingroup PkgRicciFlowRef

reads the polygon soup stored in the file `filename`, exactly as stored.

The format is chosen by the extension, case-insensitively: `.off` (ASCII OFF with the optional
`[ST][C][N][4][n]OFF` keyword, and binary OFF: `read_off()`), `.obj` (Wavefront OBJ: `v` and `f`
lines; `f` entries `i`, `i/t`, `i/t/n`, `i//n` and negative relative indices; all other lines are
ignored: `read_obj()`), `.ply` (ASCII and binary PLY: the `x y z` of the `vertex` element and the
`vertex_indices` list of the `face` element: `read_ply()`) and `.stl` (ASCII and binary STL:
`read_stl()`), each optionally followed by `.gz` (gzip-compressed; requires linking zlib).

Nothing is repaired: vertices are kept in file order (unreferenced and duplicate vertices
included), polygons in file order with their size and orientation, and indices as read (0-based).
A face index that does not refer to an existing vertex is kept, so that the input checks report
`Status::INVALID_FACE_INDEX`; an index that cannot denote any vertex at all (negative in OFF/PLY,
`0` or a relative index before the first vertex in OBJ, or too large for `std::size_t`) is stored as
`std::numeric_limits<std::size_t>::max()`. Non-finite coordinates (`nan`, `inf`) are read as such,
so that the checks report `Status::NON_FINITE_COORDINATES`. STL stores no indices: its triangle
corners with equal coordinates become one vertex (corners with a NaN coordinate are never merged).

An empty file, or an empty mesh such as `OFF 0 0 0`, is read as an empty soup with `Status::OK`.

\param filename the file to read
\param soup receives the soup; it is replaced on success and left unchanged on failure
\param detail if not null, receives a short message on failure (for example
       `"line 12: expected 3 coordinates"`); cleared on success

\returns `Status::OK` on success, `Status::UNSUPPORTED_FILE_FORMAT` for an unknown extension,
         `Status::FILE_NOT_READABLE` if the file cannot be opened or read,
         `Status::FILE_PARSE_ERROR` if the content is malformed or truncated (for example an OFF
         file with fewer vertices or faces than its header declares, or a corrupt gzip stream).

This function never writes to `std::cout` or `std::cerr`.
*/
inline Status read_polygon_soup(const std::string& filename, Polygon_soup& soup, std::string* detail = nullptr)
{
  bool gz = false;
  std::string ext;
  const internal::Mesh_format format = internal::format_from_filename(filename, gz, ext);
  if(format == internal::Mesh_format::UNKNOWN)
    return internal::fail(Status::UNSUPPORTED_FILE_FORMAT, detail,
                          "unsupported file extension '" + ext + (gz ? ".gz" : "") +
                          "' (use .off, .obj, .ply or .stl, optionally followed by .gz)");
  std::string contents;
  Status s = internal::read_file_contents(filename, gz, contents, detail);
  if(s != Status::OK)
    return s;

  const char* b = contents.data();
  const char* e = b + contents.size();
  switch(format)
  {
    case internal::Mesh_format::OFF: return read_off(b, e, soup, detail);
    case internal::Mesh_format::OBJ: return read_obj(b, e, soup, detail);
    case internal::Mesh_format::PLY: return read_ply(b, e, soup, detail);
    case internal::Mesh_format::STL: return read_stl(b, e, soup, detail);
    case internal::Mesh_format::UNKNOWN: break;
  }
  return internal::fail(Status::UNSUPPORTED_FILE_FORMAT, detail, "unsupported file format"); // not reached: refused above
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_READ_POLYGON_SOUP_H
