// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_READ_OFF_H
#define CGAL_RICCI_FLOW_IO_READ_OFF_H

/// \file read_off.h
/// Reading OFF (ASCII, with the optional `[ST][C][N][4][n]OFF` keyword, and Geomview's binary OFF)
/// from a buffer into a `Polygon_soup`, exactly as stored; `read_polygon_soup.h` reads `.off`
/// files (and `.off.gz`) with it.

#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/IO/internal/text_cursor.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

/// What the keyword of a binary OFF file says about its vertex records.
struct Binary_off_layout
{
  bool homogeneous = false;     // 4OFF: x y z w
  bool ndim = false;            // nOFF: the dimension comes first
  std::size_t vertex_floats = 3; // coordinates, then normal (N), colour (C, RGBA), texture (ST)
};

/// Big-endian 32-bit words of a binary OFF file, with bounds checks.
class Big_endian_reader
{
public:
  Big_endian_reader(const char* b, const char* e) : b_(b), p_(b), e_(e) {}
  bool u32(std::uint32_t& v)
  {
    if(e_ - p_ < 4) return false;
    const unsigned char* q = reinterpret_cast<const unsigned char*>(p_);
    v = (std::uint32_t(q[0]) << 24) | (std::uint32_t(q[1]) << 16) | (std::uint32_t(q[2]) << 8) | std::uint32_t(q[3]);
    p_ += 4;
    return true;
  }
  bool i32(std::int32_t& v)
  {
    std::uint32_t u = 0;
    if(!u32(u)) return false;
    std::memcpy(&v, &u, 4);
    return true;
  }
  bool f32(double& v)
  {
    std::uint32_t u = 0;
    if(!u32(u)) return false;
    float f = 0;
    std::memcpy(&f, &u, 4);
    v = double(f);
    return true;
  }
  bool skip(std::size_t words)
  {
    if(std::size_t(e_ - p_) / 4 < words) return false;
    p_ += 4 * words;
    return true;
  }
  std::size_t remaining_words() const { return std::size_t(e_ - p_) / 4; }
  bool at_end() const { return p_ == e_; }
  std::size_t offset() const { return std::size_t(p_ - b_); }
private:
  const char* b_;
  const char* p_;
  const char* e_;
};

/// Parses the data of binary OFF (Geomview's format, after the `[ST][C][N][4][n]OFF BINARY`
/// line): big-endian 32-bit integers `nv nf ne` (after the dimension for nOFF), `nv` vertex
/// records of 32-bit floats (coordinates, then the normal, colour and texture coordinates the
/// keyword announces, which are skipped), then per face `n`, `n` indices and a colour count with
/// that many floats (skipped). The floats are widened to double exactly.
inline Status parse_binary_off(const char* b, const char* e, const Binary_off_layout& layout, Polygon_soup& soup,
                               std::string* detail)
{
  Big_endian_reader r(b, e);
  auto at_byte = [&r](const std::string& msg) { return "binary OFF, byte " + std::to_string(r.offset()) + ": " + msg; };
  if(layout.ndim)
  {
    std::int32_t dim = 0;
    if(!r.i32(dim)) return fail(Status::FILE_PARSE_ERROR, detail, at_byte("file ends before the dimension of nOFF"));
    if(dim != 3) return fail(Status::FILE_PARSE_ERROR, detail, at_byte("only dimension 3 is supported, found " + std::to_string(dim)));
  }
  std::int32_t counts[3] = {0, 0, 0};
  for(int k = 0; k < 3; ++k)
    if(!r.i32(counts[k])) return fail(Status::FILE_PARSE_ERROR, detail, at_byte("file ends before the vertex, face and edge counts"));
  if(counts[0] < 0 || counts[1] < 0)
    return fail(Status::FILE_PARSE_ERROR, detail, at_byte("negative vertex or face count"));
  const std::size_t nv = std::size_t(counts[0]), nf = std::size_t(counts[1]);
  const std::string header = " (header: " + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces)";
  if(r.remaining_words() / layout.vertex_floats < nv)
    return fail(Status::FILE_PARSE_ERROR, detail, "binary OFF: file ends before the " + std::to_string(nv) + " vertices" + header);
  soup.points.reserve(nv);
  for(std::size_t i = 0; i < nv; ++i)
  {
    double x[4] = {0, 0, 0, 1};
    const std::size_t nc = layout.homogeneous ? 4 : 3;
    for(std::size_t k = 0; k < nc; ++k) r.f32(x[k]);
    r.skip(layout.vertex_floats - nc);
    if(layout.homogeneous)
      soup.points.push_back({{x[0] / x[3], x[1] / x[3], x[2] / x[3]}});
    else
      soup.points.push_back({{x[0], x[1], x[2]}});
  }
  soup.polygons.reserve((std::min)(nf, r.remaining_words() / 2 + 1));
  for(std::size_t i = 0; i < nf; ++i)
  {
    std::int32_t n = 0;
    if(!r.i32(n))
      return fail(Status::FILE_PARSE_ERROR, detail, "binary OFF: file ends after " + std::to_string(i) + " of " + std::to_string(nf) + " faces" + header);
    if(n < 0 || std::size_t(n) > r.remaining_words())
      return fail(Status::FILE_PARSE_ERROR, detail, at_byte("face " + std::to_string(i) + " declares " + std::to_string(n) + " vertices"));
    std::vector<std::size_t> polygon(static_cast<std::size_t>(n));
    for(std::size_t k = 0; k < polygon.size(); ++k)
    {
      std::int32_t index = 0;
      r.i32(index);
      polygon[k] = index < 0 ? invalid_soup_index : std::size_t(index);
    }
    std::int32_t colours = 0;
    if(!r.i32(colours) || colours < 0 || !r.skip(std::size_t(colours)))
      return fail(Status::FILE_PARSE_ERROR, detail, at_byte("face " + std::to_string(i) + ": missing or truncated colour"));
    soup.polygons.push_back(std::move(polygon));
  }
  if(!r.at_end())
    return fail(Status::FILE_PARSE_ERROR, detail, at_byte("unexpected data after the last face" + header));
  return Status::OK;
}

/// What the optional keyword of an OFF file says.
struct Off_keyword
{
  bool has_keyword = false;                              // the first token is a `[ST][C][N][4][n]OFF` keyword
  bool homogeneous = false;                              // 4OFF: x y z w
  bool ndim = false;                                     // nOFF: the dimension comes first
  bool texture = false, colour = false, normal = false;  // ST, C, N: fields after the coordinates
};

/// Reads the optional keyword from the first token `[tb, te)` and collects the other tokens of the
/// first line in `pending` (the first token too when it is not a keyword).
inline Status parse_off_keyword(Text_cursor& c, const char* tb, const char* te, Off_keyword& kw,
                                std::vector<Token>& pending, std::string* detail)
{
  const std::string first(tb, te);
  const std::size_t off_pos = first.rfind("OFF");
  kw.has_keyword = (off_pos != std::string::npos && off_pos + 3 == first.size());
  if(kw.has_keyword)
  {
    std::string prefix = first.substr(0, off_pos);
    if(prefix.compare(0, 2, "ST") == 0) { kw.texture = true; prefix.erase(0, 2); }
    if(!prefix.empty() && prefix[0] == 'C') { kw.colour = true; prefix.erase(0, 1); }
    if(!prefix.empty() && prefix[0] == 'N') { kw.normal = true; prefix.erase(0, 1); }
    if(!prefix.empty() && prefix[0] == '4') { kw.homogeneous = true; prefix.erase(0, 1); }
    if(!prefix.empty() && prefix[0] == 'n') { kw.ndim = true; prefix.erase(0, 1); }
    if(!prefix.empty())
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "unknown OFF header keyword " + quote(tb, te)));
  }
  else
  {
    pending.push_back(Token(tb, te));
  }
  while(c.token_in_line(tb, te))
    pending.push_back(Token(tb, te));
  return Status::OK;
}

/// Reads the header counts of ASCII OFF: the dimension for nOFF (which must be 3), `nv`, `nf` and
/// the optional edge count on the line of the face count, from the first line's tokens `pending`
/// and then from the following lines.
inline Status parse_off_counts(Text_cursor& c, const std::vector<Token>& pending, bool ndim, std::size_t& nv,
                               std::size_t& nf, std::string* detail)
{
  const char* tb = nullptr;
  const char* te = nullptr;
  std::size_t pi = 0;
  bool last_from_pending = true;
  auto next_header_token = [&](const char*& hb, const char*& he) -> bool
  {
    if(pi < pending.size())
    {
      hb = pending[pi].first;
      he = pending[pi].second;
      ++pi;
      last_from_pending = true;
      return true;
    }
    if(pi == pending.size())
    {
      c.skip_line(); // the first line is used up
      ++pi;
    }
    last_from_pending = false;
    return c.next_token(hb, he);
  };

  if(ndim)
  {
    std::size_t dim = 0;
    if(!next_header_token(tb, te))
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "file ends before the dimension of nOFF"));
    if(!parse_count(tb, te, dim) || dim != 3)
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "only dimension 3 is supported, found " + quote(tb, te)));
  }
  std::size_t ne = 0;
  if(!next_header_token(tb, te))
    return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "file ends before the vertex count"));
  if(!parse_count(tb, te, nv))
    return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected the vertex count, found " + quote(tb, te)));
  if(!next_header_token(tb, te))
    return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "file ends before the face count"));
  if(!parse_count(tb, te, nf))
    return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected the face count, found " + quote(tb, te)));
  // the optional edge count is on the line of the face count
  bool has_ne = false;
  if(last_from_pending)
  {
    if(pi < pending.size()) { tb = pending[pi].first; te = pending[pi].second; has_ne = true; }
  }
  else
  {
    has_ne = c.token_in_line(tb, te);
  }
  if(has_ne && !parse_count(tb, te, ne))
    return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected the edge count, found " + quote(tb, te)));
  c.skip_line();
  return Status::OK;
}

/// Reads the `nv` vertex lines and the `nf` face lines of ASCII OFF from the cursor `c` over
/// `[b, e)`, then checks that nothing follows.
inline Status parse_off_elements(const char* b, const char* e, Text_cursor& c, bool homogeneous, std::size_t nv,
                                 std::size_t nf, Polygon_soup& soup, std::string* detail)
{
  const char* tb = nullptr;
  const char* te = nullptr;
  const std::size_t bytes = static_cast<std::size_t>(e - b);
  soup.points.reserve((std::min)(nv, bytes / 6 + 1));
  soup.polygons.reserve((std::min)(nf, bytes / 4 + 1));
  const std::size_t ncoords = homogeneous ? 4 : 3;
  const std::string counts = " (header: " + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces)";

  for(std::size_t i = 0; i < nv; ++i)
  {
    if(!c.next_content_line())
      return fail(Status::FILE_PARSE_ERROR, detail, "file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices" + counts);
    double x[4] = {0, 0, 0, 1};
    for(std::size_t k = 0; k < ncoords; ++k)
    {
      if(!c.token_in_line(tb, te))
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected " + std::to_string(ncoords) + " coordinates for vertex " + std::to_string(i)));
      if(!parse_double(tb, te, x[k]))
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected a coordinate, found " + quote(tb, te)));
    }
    if(homogeneous)
      soup.points.push_back({{x[0] / x[3], x[1] / x[3], x[2] / x[3]}});
    else
      soup.points.push_back({{x[0], x[1], x[2]}});
    c.skip_line();
  }

  for(std::size_t i = 0; i < nf; ++i)
  {
    if(!c.next_content_line())
      return fail(Status::FILE_PARSE_ERROR, detail, "file ends after " + std::to_string(i) + " of " + std::to_string(nf) + " faces" + counts);
    std::size_t n = 0;
    c.token_in_line(tb, te);
    if(!parse_count(tb, te, n))
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected the number of vertices of face " + std::to_string(i) + ", found " + quote(tb, te)));
    std::vector<std::size_t> polygon;
    polygon.reserve((std::min)(n, std::size_t(64))); // n is not trusted before the indices are read
    for(std::size_t k = 0; k < n; ++k)
    {
      std::size_t index = 0;
      if(!c.token_in_line(tb, te))
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "face " + std::to_string(i) + " has fewer than the " + std::to_string(n) + " vertex indices it declares"));
      if(!parse_index(tb, te, index))
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected a vertex index, found " + quote(tb, te)));
      polygon.push_back(index);
    }
    soup.polygons.push_back(std::move(polygon));
    c.skip_line();
  }

  if(c.next_content_line())
    return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "unexpected data after the last face" + counts));
  return Status::OK;
}

/// Parses OFF: an optional `[ST][C][N][4][n]OFF` keyword, the counts `nv nf [ne]`, then one
/// vertex per line (values after the coordinates, such as normals or colours, are ignored) and one
/// face per line (`n i_1 ... i_n`, values after the indices, such as colours, are ignored).
/// `#` starts a comment. Data after the last face is an error. `OFF BINARY` files go to
/// `parse_binary_off()`.
inline Status parse_off(const char* b, const char* e, Polygon_soup& soup, std::string* detail)
{
  Text_cursor c(b, e);
  const char* tb = nullptr;
  const char* te = nullptr;
  if(!c.next_token(tb, te))
    return Status::OK; // empty file: empty soup

  // tokens of the first line, after the keyword if there is one
  std::vector<Token> pending;
  Off_keyword kw;
  Status s = parse_off_keyword(c, tb, te, kw, pending, detail);
  if(s != Status::OK)
    return s;
  if(kw.has_keyword && !pending.empty() && token_equals(pending[0].first, pending[0].second, "binary"))
  {
    if(pending.size() > 1)
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "unexpected " + quote(pending[1].first, pending[1].second) + " after OFF BINARY"));
    // the binary data starts after the end of the keyword line
    const char* data = pending[0].second;
    while(data < e && *data != '\n') ++data;
    if(data < e) ++data;
    Binary_off_layout layout;
    layout.homogeneous = kw.homogeneous;
    layout.ndim = kw.ndim;
    layout.vertex_floats = (kw.homogeneous ? 4 : 3) + (kw.normal ? 3 : 0) + (kw.colour ? 4 : 0) + (kw.texture ? 2 : 0);
    return parse_binary_off(data, e, layout, soup, detail);
  }
  if(!kw.has_keyword)
  {
    std::size_t n = 0;
    if(!parse_count(pending[0].first, pending[0].second, n))
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected the OFF header, found " + quote(pending[0].first, pending[0].second)));
  }
  std::size_t nv = 0, nf = 0;
  s = parse_off_counts(c, pending, kw.ndim, nv, nf, detail);
  if(s != Status::OK)
    return s;
  return parse_off_elements(b, e, c, kw.homogeneous, nv, nf, soup, detail);
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgRicciFlowRef

reads the OFF data in the buffer `[begin, end)` (the contents of an `.off` file, not compressed)
into `soup`, exactly as stored: ASCII OFF with the optional `[ST][C][N][4][n]OFF` keyword (the
values after a vertex's coordinates and after a face's indices, such as normals, colours and
texture coordinates, are ignored; `4OFF` coordinates are divided by w; `nOFF` needs dimension 3)
and Geomview's binary OFF (`OFF BINARY`: big-endian 32-bit counts, float32 records widened to
double exactly). A face index is kept as read (0-based), a negative one becomes
`std::numeric_limits<std::size_t>::max()`. An empty buffer or `OFF 0 0 0` gives an empty soup.

\param begin, end the buffer
\param soup receives the soup; it is replaced on success and left unchanged on failure
\param detail if not null, receives a short message on failure (for example
       `"line 12: expected 3 coordinates"`); cleared on success

\returns `Status::OK`, or `Status::FILE_PARSE_ERROR` if the data are malformed or truncated
(fewer vertices or faces than the header declares, data after the last face).

\sa `read_polygon_soup()`, which reads `.off` and `.off.gz` files with it
*/
inline Status read_off(const char* begin, const char* end, Polygon_soup& soup, std::string* detail = nullptr)
{
  return internal::read_soup_buffer(internal::parse_off, begin, end, soup, detail);
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_READ_OFF_H
