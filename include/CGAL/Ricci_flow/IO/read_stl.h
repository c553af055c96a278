// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_READ_STL_H
#define CGAL_RICCI_FLOW_IO_READ_STL_H

/// \file read_stl.h
/// Reading STL (ASCII and binary) from a buffer into a `Polygon_soup`, with the triangle corners
/// of equal coordinates merged into one vertex; `read_polygon_soup.h` reads `.stl` files (and
/// `.stl.gz`) with it.

#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/IO/internal/text_cursor.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

/// Gives STL corners indices: corners with equal coordinates share one vertex (NaN coordinates
/// never compare equal, so such corners get a vertex each).
class Stl_vertex_map
{
public:
  /// The index of the vertex at `p`, appending it to `points` if new.
  std::size_t index(const std::array<double, 3>& p, std::vector<std::array<double, 3> >& points)
  {
    if(std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2]))
    {
      points.push_back(p);
      return points.size() - 1;
    }
    // +0 and -0 compare equal: normalise before hashing
    const std::array<double, 3> key = {{p[0] + 0.0, p[1] + 0.0, p[2] + 0.0}};
    const auto r = map_.emplace(key, points.size());
    if(r.second)
      points.push_back(p);
    return r.first->second;
  }

private:
  struct Hash
  {
    std::size_t operator()(const std::array<double, 3>& p) const
    {
      std::uint64_t h = 1469598103934665603ULL;
      for(double x : p)
      {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &x, sizeof(bits));
        h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      }
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<std::array<double, 3>, std::size_t, Hash> map_;
};

/// Parses binary STL (80-byte header, triangle count, 50 bytes per triangle).
inline Status parse_binary_stl(const char* b, const char* e, Polygon_soup& soup, std::string* detail)
{
  const std::size_t size = static_cast<std::size_t>(e - b);
  std::uint32_t n32 = 0;
  unsigned char nb[4];
  std::memcpy(nb, b + 80, 4);
  n32 = static_cast<std::uint32_t>(nb[0]) | (static_cast<std::uint32_t>(nb[1]) << 8) |
        (static_cast<std::uint32_t>(nb[2]) << 16) | (static_cast<std::uint32_t>(nb[3]) << 24);
  const std::size_t n = n32;
  if(size < 84 + 50 * n)
    return fail(Status::FILE_PARSE_ERROR, detail, "binary STL: the header declares " + std::to_string(n) + " triangles but the file holds " + std::to_string((size - 84) / 50));
  Stl_vertex_map map;
  soup.polygons.reserve(n);
  const unsigned char* q = reinterpret_cast<const unsigned char*>(b) + 84;
  for(std::size_t t = 0; t < n; ++t, q += 50)
  {
    std::vector<std::size_t> tri(3);
    for(std::size_t k = 0; k < 3; ++k)
    {
      std::array<double, 3> pt;
      for(std::size_t d = 0; d < 3; ++d)
      {
        const unsigned char* f = q + 12 + 12 * k + 4 * d;
        const std::uint32_t bits = static_cast<std::uint32_t>(f[0]) | (static_cast<std::uint32_t>(f[1]) << 8) |
                                   (static_cast<std::uint32_t>(f[2]) << 16) | (static_cast<std::uint32_t>(f[3]) << 24);
        float x;
        std::memcpy(&x, &bits, 4);
        pt[d] = static_cast<double>(x);
      }
      tri[k] = map.index(pt, soup.points);
    }
    soup.polygons.push_back(std::move(tri));
  }
  return Status::OK;
}

/// Parses ASCII STL (`solid` ... `facet normal` ... `outer loop` ... `vertex x y z` ... `endloop`
/// `endfacet` ... `endsolid`; several solids are concatenated).
inline Status parse_ascii_stl(const char* b, const char* e, Polygon_soup& soup, std::string* detail)
{
  Text_cursor c(b, e);
  const char* tb = nullptr;
  const char* te = nullptr;
  Stl_vertex_map map;
  // next token into [tb, te); tb is null at the end of the text
  auto next = [&]() -> bool
  {
    tb = te = nullptr;
    return c.next_token(tb, te);
  };
  auto expect = [&](const char* word) -> bool { return next() && token_equals(tb, te, word); };
  auto expected = [&](const std::string& what) -> Status
  {
    if(tb == nullptr)
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "file ends early: expected " + what));
    return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected " + what + ", found " + quote(tb, te)));
  };
  while(next())
  {
    if(!token_equals(tb, te, "solid"))
      return expected("'solid'");
    c.skip_line(); // solid name
    for(;;)
    {
      if(!next())
        return expected("'facet' or 'endsolid'");
      if(token_equals(tb, te, "endsolid"))
      {
        c.skip_line(); // solid name
        break;
      }
      if(!token_equals(tb, te, "facet"))
        return expected("'facet' or 'endsolid'");
      if(!expect("normal"))
        return expected("'normal'");
      for(std::size_t k = 0; k < 3; ++k)
      {
        double x = 0;
        if(!next() || !parse_double(tb, te, x))
          return expected("a normal coordinate");
      }
      if(!expect("outer")) return expected("'outer'");
      if(!expect("loop")) return expected("'loop'");
      std::vector<std::size_t> polygon;
      for(;;)
      {
        if(!next())
          return expected("'vertex' or 'endloop'");
        if(token_equals(tb, te, "endloop"))
          break;
        if(!token_equals(tb, te, "vertex"))
          return expected("'vertex' or 'endloop'");
        std::array<double, 3> pt;
        for(std::size_t k = 0; k < 3; ++k)
          if(!next() || !parse_double(tb, te, pt[k]))
            return expected("a vertex coordinate");
        polygon.push_back(map.index(pt, soup.points));
      }
      if(polygon.empty())
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "facet without vertices"));
      if(!expect("endfacet")) return expected("'endfacet'");
      soup.polygons.push_back(std::move(polygon));
    }
  }
  return Status::OK;
}

/// Parses STL, deciding between binary and ASCII: a file whose size is exactly
/// 84 + 50 * (its triangle count) is binary even if it starts with `solid`; otherwise a file
/// starting with `solid` is ASCII and any other file of at least 84 bytes is binary.
inline Status parse_stl(const char* b, const char* e, Polygon_soup& soup, std::string* detail)
{
  const std::size_t size = static_cast<std::size_t>(e - b);
  const char* q = b;
  while(q != e && (*q == ' ' || *q == '\t' || *q == '\r' || *q == '\n'))
    ++q;
  if(q == e)
    return Status::OK; // empty file
  bool starts_with_solid = (e - q >= 5 && token_equals(q, q + 5, "solid") &&
                            (e - q == 5 || q[5] == ' ' || q[5] == '\t' || q[5] == '\r' || q[5] == '\n'));
  if(size >= 84)
  {
    const unsigned char* nb = reinterpret_cast<const unsigned char*>(b) + 80;
    const std::size_t n = static_cast<std::size_t>(nb[0]) | (static_cast<std::size_t>(nb[1]) << 8) |
                          (static_cast<std::size_t>(nb[2]) << 16) | (static_cast<std::size_t>(nb[3]) << 24);
    if(size == 84 + 50 * n || !starts_with_solid)
      return parse_binary_stl(b, e, soup, detail);
  }
  if(!starts_with_solid)
    return fail(Status::FILE_PARSE_ERROR, detail, "neither an ASCII STL file (no 'solid') nor a binary one (shorter than 84 bytes)");
  return parse_ascii_stl(b, e, soup, detail);
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgRicciFlowRef

reads the STL data in the buffer `[begin, end)` (the contents of an `.stl` file, not compressed)
into `soup`. Binary STL (an 80-byte header, a little-endian triangle count, 50 bytes per
triangle with float32 coordinates widened to double exactly) and ASCII STL (`solid` ...
`facet normal` ... `outer loop` ... `vertex x y z` ... `endloop` `endfacet` ... `endsolid`,
several solids concatenated) are told apart thus: a buffer whose size is exactly 84 + 50 * (its
triangle count) is binary even if it starts with `solid`; otherwise one starting with `solid` is
ASCII and any other of at least 84 bytes is binary. STL stores no indices: the corners with equal
coordinates become one vertex (+0 and -0 are equal; a corner with a NaN coordinate gets a vertex
of its own), numbered in the order of their first corner. An empty buffer gives an empty soup.

\param begin, end the buffer
\param soup receives the soup; it is replaced on success and left unchanged on failure
\param detail if not null, receives a short message on failure (for example
       `"line 7: expected 'loop', found 'lop'"`); cleared on success

\returns `Status::OK`, or `Status::FILE_PARSE_ERROR` if the data are malformed or truncated (a
binary triangle count larger than the data, an ASCII file that ends early).

\sa `read_polygon_soup()`, which reads `.stl` and `.stl.gz` files with it
*/
inline Status read_stl(const char* begin, const char* end, Polygon_soup& soup, std::string* detail = nullptr)
{
  return internal::read_soup_buffer(internal::parse_stl, begin, end, soup, detail);
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_READ_STL_H
