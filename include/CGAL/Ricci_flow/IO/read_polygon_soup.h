// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_READ_POLYGON_SOUP_H
#define CGAL_RICCI_FLOW_IO_READ_POLYGON_SOUP_H

/// \file read_polygon_soup.h
/// Reading OFF (ASCII and binary), OBJ, PLY (ASCII and binary) and STL (ASCII and binary) files,
/// optionally gzip-compressed, into a `Polygon_soup`, exactly as stored in the file. Other formats
/// are `Status::UNSUPPORTED_FILE_FORMAT`; the `ricci_flow` program then tries CGAL's reader
/// (`CGAL::IO::read_polygon_soup()`, which adds GOCAD `.ts`).
///
/// Link note: `.gz` support uses zlib (`gzopen()`, `gzread()`), so a program that includes this
/// header must link zlib (in CMake: `target_link_libraries(prog PRIVATE ZLIB::ZLIB)` after
/// `find_package(ZLIB REQUIRED)`). Define `CGAL_RICCI_FLOW_NO_ZLIB` before including this header
/// to build without zlib; `.gz` files are then reported as `Status::UNSUPPORTED_FILE_FORMAT`.
///
/// Implementation note: the four formats are parsed by the small strict parsers below and not by
/// `CGAL::IO::read_OFF()` / `read_OBJ()` / `read_PLY()` / `read_STL()`, because in CGAL 5.5.1
/// those readers (tested) reject out-of-range face indices (OFF, OBJ) instead of keeping them,
/// cannot read `nan` or `inf` coordinates (OFF, ASCII PLY, ASCII STL), mis-read OBJ face entries
/// separated by tabs, reject OBJ files with `l` lines or without faces, reject PLY index lists
/// other than 32-bit ones and then print to `std::cerr` even when not verbose, and accept a
/// truncated ASCII STL file. The file is read into memory (decompressed for `.gz`) and parsed
/// from there, without `std::istream` and independently of the C locale.

#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Status.h>

#ifndef CGAL_RICCI_FLOW_NO_ZLIB
#include <zlib.h> // link zlib (ZLIB::ZLIB)
#endif

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

/// The index stored for a face corner that cannot denote any vertex (negative, zero in OBJ, too
/// large for `std::size_t`); it is out of range for every soup, so the input checks report it.
constexpr std::size_t invalid_soup_index = (std::numeric_limits<std::size_t>::max)();

/// Supported file formats.
enum class Mesh_format { UNKNOWN, OFF, OBJ, PLY, STL };

/// Sets `*detail` to `msg` if `detail` is not null; returns `s`.
inline Status fail(Status s, std::string* detail, const std::string& msg)
{
  if(detail != nullptr)
    *detail = msg;
  return s;
}

/// `"line N: " + msg`.
inline std::string at_line(std::size_t line, const std::string& msg)
{
  return "line " + std::to_string(line) + ": " + msg;
}

/// ASCII lower case of `s`.
inline std::string to_lower(std::string s)
{
  for(char& c : s)
    if(c >= 'A' && c <= 'Z')
      c = static_cast<char>(c - 'A' + 'a');
  return s;
}

/// Case-insensitive comparison of the token `[b, e)` with the lower-case word `w`.
inline bool token_equals(const char* b, const char* e, const char* w)
{
  const std::size_t n = std::strlen(w);
  if(static_cast<std::size_t>(e - b) != n)
    return false;
  for(std::size_t i = 0; i < n; ++i)
  {
    char c = b[i];
    if(c >= 'A' && c <= 'Z')
      c = static_cast<char>(c - 'A' + 'a');
    if(c != w[i])
      return false;
  }
  return true;
}

/// The token `[b, e)` as a string, shortened for messages.
inline std::string quote(const char* b, const char* e)
{
  std::string s(b, static_cast<std::size_t>(e - b));
  if(s.size() > 40)
    s = s.substr(0, 40) + "...";
  return "'" + s + "'";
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

// ------------------------------------------------------------------------------------------------
// numbers

/// Value of a decimal floating-point token that `std::from_chars` reports as out of range:
/// +-infinity on overflow, +-0 on underflow.
inline double out_of_range_value(const char* b, const char* e)
{
  bool negative = false;
  if(b != e && (*b == '-' || *b == '+'))
  {
    negative = (*b == '-');
    ++b;
  }
  // decimal exponent of the leading digit of the mantissa
  long long lead = 0;
  bool seen_nonzero = false, after_point = false;
  long long zeros_after_point = 0, digits_before_point = 0;
  for(; b != e && *b != 'e' && *b != 'E'; ++b)
  {
    if(*b == '.') { after_point = true; continue; }
    if(!after_point)
    {
      if(seen_nonzero || *b != '0') { seen_nonzero = true; ++digits_before_point; }
    }
    else if(!seen_nonzero)
    {
      if(*b == '0') ++zeros_after_point;
      else seen_nonzero = true;
    }
  }
  lead = (digits_before_point > 0) ? digits_before_point - 1 : -zeros_after_point - 1;
  long long exponent = 0;
  if(b != e)
  {
    ++b; // 'e'
    bool eneg = false;
    if(b != e && (*b == '-' || *b == '+')) { eneg = (*b == '-'); ++b; }
    for(; b != e; ++b)
      if(exponent < 100000000)
        exponent = exponent * 10 + (*b - '0');
    if(eneg)
      exponent = -exponent;
  }
  const double r = (lead + exponent > 0) ? std::numeric_limits<double>::infinity() : 0.0;
  return negative ? -r : r;
}

/// Parses the whole token `[b, e)` as a double (locale-independent; accepts a leading `+`,
/// `nan`, `inf`, `infinity` in any case); false if it is not a number.
inline bool parse_double(const char* b, const char* e, double& v)
{
  if(b == e)
    return false;
  const char* s = b;
  if(*s == '+')
  {
    ++s;
    if(s == e || *s == '+' || *s == '-')
      return false;
  }
  const std::from_chars_result r = std::from_chars(s, e, v);
  if(r.ptr != e)
    return false;
  if(r.ec == std::errc())
    return true;
  if(r.ec == std::errc::result_out_of_range)
  {
    v = out_of_range_value(b, e);
    return true;
  }
  return false;
}

/// Result of `parse_integer()`.
enum class Int_parse { OK, OUT_OF_RANGE, NOT_AN_INTEGER };

/// Parses the whole token `[b, e)` as a decimal integer (accepts a leading `+`).
inline Int_parse parse_integer(const char* b, const char* e, long long& v)
{
  if(b == e)
    return Int_parse::NOT_AN_INTEGER;
  const char* s = b;
  if(*s == '+')
  {
    ++s;
    if(s == e || *s == '+' || *s == '-')
      return Int_parse::NOT_AN_INTEGER;
  }
  const std::from_chars_result r = std::from_chars(s, e, v, 10);
  if(r.ptr != e)
    return Int_parse::NOT_AN_INTEGER;
  if(r.ec == std::errc())
    return Int_parse::OK;
  if(r.ec == std::errc::result_out_of_range)
    return Int_parse::OUT_OF_RANGE;
  return Int_parse::NOT_AN_INTEGER;
}

/// Parses a non-negative count; false if the token is not one.
inline bool parse_count(const char* b, const char* e, std::size_t& n)
{
  long long v = 0;
  if(parse_integer(b, e, v) != Int_parse::OK || v < 0)
    return false;
  n = static_cast<std::size_t>(v);
  return true;
}

/// Parses a 0-based vertex index token; an index that cannot denote a vertex (negative or too
/// large) becomes `invalid_soup_index`. False if the token is not an integer.
inline bool parse_index(const char* b, const char* e, std::size_t& index)
{
  long long v = 0;
  const Int_parse r = parse_integer(b, e, v);
  if(r == Int_parse::NOT_AN_INTEGER)
    return false;
  index = (r == Int_parse::OK && v >= 0) ? static_cast<std::size_t>(v) : invalid_soup_index;
  return true;
}

// ------------------------------------------------------------------------------------------------
// text cursor

/// A cursor over text with line counting, tokens separated by blanks, `#` comments to the end of
/// the line, and optionally OBJ's backslash line continuation.
class Text_cursor
{
public:
  /// Cursor over `[b, e)`; a leading UTF-8 byte order mark is skipped.
  Text_cursor(const char* b, const char* e, bool continuation = false)
    : p_(b), end_(e), continuation_(continuation)
  {
    if(end_ - p_ >= 3 && static_cast<unsigned char>(p_[0]) == 0xEF &&
       static_cast<unsigned char>(p_[1]) == 0xBB && static_cast<unsigned char>(p_[2]) == 0xBF)
      p_ += 3;
  }

  /// 1-based number of the line the cursor is on.
  std::size_t line() const { return line_; }

  /// True at the end of the current line (end of text, newline or comment).
  bool at_line_end()
  {
    skip_blanks();
    return p_ == end_ || *p_ == '\n' || *p_ == '#';
  }

  /// Next token of the current line, if any.
  bool token_in_line(const char*& b, const char*& e)
  {
    if(at_line_end())
      return false;
    b = p_;
    while(p_ != end_ && !is_blank(*p_) && *p_ != '\n' && *p_ != '#')
      ++p_;
    e = p_;
    return true;
  }

  /// Moves to the beginning of the next line.
  void skip_line()
  {
    while(p_ != end_ && *p_ != '\n')
      ++p_;
    if(p_ != end_)
    {
      ++p_;
      ++line_;
    }
  }

  /// Moves to the first token at or after the cursor, skipping blank and comment lines;
  /// false at the end of the text.
  bool next_content_line()
  {
    for(;;)
    {
      if(!at_line_end())
        return true;
      if(p_ == end_)
        return false;
      skip_line();
    }
  }

  /// Next token, on this line or a following one.
  bool next_token(const char*& b, const char*& e)
  {
    return next_content_line() && token_in_line(b, e);
  }

  /// The rest of the text, from the cursor.
  const char* position() const { return p_; }

private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

  void skip_blanks()
  {
    for(;;)
    {
      while(p_ != end_ && is_blank(*p_))
        ++p_;
      if(continuation_ && p_ != end_ && *p_ == '\\')
      {
        const char* q = p_ + 1;
        while(q != end_ && (*q == '\r' || *q == ' ' || *q == '\t'))
          ++q;
        if(q != end_ && *q == '\n')
        {
          p_ = q + 1;
          ++line_;
          continue;
        }
        if(q == end_)
        {
          p_ = q;
          continue;
        }
      }
      break;
    }
  }

  const char* p_;
  const char* end_;
  std::size_t line_ = 1;
  bool continuation_;
};

// ------------------------------------------------------------------------------------------------
// OFF

/// A token `[first, second)` of the text being parsed.
typedef std::pair<const char*, const char*> Token;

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
  bool homogeneous = false;
  bool ndim = false;
  bool texture = false, colour = false, normal = false;
  const std::string first(tb, te);
  const std::size_t off_pos = first.rfind("OFF");
  const bool has_keyword = (off_pos != std::string::npos && off_pos + 3 == first.size());
  if(has_keyword)
  {
    std::string prefix = first.substr(0, off_pos);
    if(prefix.compare(0, 2, "ST") == 0) { texture = true; prefix.erase(0, 2); }
    if(!prefix.empty() && prefix[0] == 'C') { colour = true; prefix.erase(0, 1); }
    if(!prefix.empty() && prefix[0] == 'N') { normal = true; prefix.erase(0, 1); }
    if(!prefix.empty() && prefix[0] == '4') { homogeneous = true; prefix.erase(0, 1); }
    if(!prefix.empty() && prefix[0] == 'n') { ndim = true; prefix.erase(0, 1); }
    if(!prefix.empty())
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "unknown OFF header keyword " + quote(tb, te)));
  }
  else
  {
    pending.push_back(Token(tb, te));
  }
  while(c.token_in_line(tb, te))
    pending.push_back(Token(tb, te));
  if(has_keyword && !pending.empty() && token_equals(pending[0].first, pending[0].second, "binary"))
  {
    if(pending.size() > 1)
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "unexpected " + quote(pending[1].first, pending[1].second) + " after OFF BINARY"));
    // the binary data starts after the end of the keyword line
    const char* data = pending[0].second;
    while(data < e && *data != '\n') ++data;
    if(data < e) ++data;
    Binary_off_layout layout;
    layout.homogeneous = homogeneous;
    layout.ndim = ndim;
    layout.vertex_floats = (homogeneous ? 4 : 3) + (normal ? 3 : 0) + (colour ? 4 : 0) + (texture ? 2 : 0);
    return parse_binary_off(data, e, layout, soup, detail);
  }
  if(!has_keyword)
  {
    std::size_t n = 0;
    if(!parse_count(pending[0].first, pending[0].second, n))
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected the OFF header, found " + quote(pending[0].first, pending[0].second)));
  }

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
  std::size_t nv = 0, nf = 0, ne = 0;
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

// ------------------------------------------------------------------------------------------------
// OBJ

/// Parses Wavefront OBJ: `v x y z [...]` and `f` lines (entries `i`, `i/t`, `i/t/n`, `i//n`,
/// negative indices relative to the vertices read so far); all other lines are ignored.
inline Status parse_obj(const char* b, const char* e, Polygon_soup& soup, std::string* detail)
{
  Text_cursor c(b, e, true /*backslash continuation*/);
  const char* tb = nullptr;
  const char* te = nullptr;
  while(c.next_content_line())
  {
    const std::size_t line = c.line();
    c.token_in_line(tb, te);
    if(te - tb == 1 && *tb == 'v')
    {
      double x[3] = {0, 0, 0};
      for(int k = 0; k < 3; ++k)
      {
        if(!c.token_in_line(tb, te))
          return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected 3 coordinates"));
        if(!parse_double(tb, te, x[k]))
          return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected a coordinate, found " + quote(tb, te)));
      }
      soup.points.push_back({{x[0], x[1], x[2]}});
    }
    else if((te - tb == 1 && *tb == 'f') || (te - tb == 2 && tb[0] == 'f' && tb[1] == 'o'))
    {
      std::vector<std::size_t> polygon;
      while(c.token_in_line(tb, te))
      {
        const char* slash = tb;
        while(slash != te && *slash != '/')
          ++slash;
        for(const char* q = slash; q != te; ++q)
          if(*q != '/' && *q != '-' && *q != '+' && (*q < '0' || *q > '9'))
            return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "malformed face entry " + quote(tb, te)));
        long long v = 0;
        const Int_parse r = parse_integer(tb, slash, v);
        if(r == Int_parse::NOT_AN_INTEGER)
          return fail(Status::FILE_PARSE_ERROR, detail, at_line(c.line(), "expected a vertex index, found " + quote(tb, te)));
        std::size_t index = invalid_soup_index;
        if(r == Int_parse::OK)
        {
          if(v > 0)
            index = static_cast<std::size_t>(v - 1);
          else if(v < 0 && static_cast<unsigned long long>(-(v + 1)) < soup.points.size())
            index = soup.points.size() - static_cast<std::size_t>(-(v + 1)) - 1; // relative: -1 is the last vertex
        }
        polygon.push_back(index);
      }
      if(polygon.empty())
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "face without vertex indices"));
      soup.polygons.push_back(std::move(polygon));
    }
    // vt, vn, vp, g, o, s, l, p, usemtl, mtllib, ...: ignored
    c.skip_line();
  }
  return Status::OK;
}

// ------------------------------------------------------------------------------------------------
// PLY

/// Scalar types of PLY.
enum class Ply_type { NONE, INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 };

/// The PLY type named `[b, e)`, `NONE` if unknown.
inline Ply_type ply_type(const std::string& s)
{
  if(s == "char" || s == "int8") return Ply_type::INT8;
  if(s == "uchar" || s == "uint8") return Ply_type::UINT8;
  if(s == "short" || s == "int16") return Ply_type::INT16;
  if(s == "ushort" || s == "uint16") return Ply_type::UINT16;
  if(s == "int" || s == "int32") return Ply_type::INT32;
  if(s == "uint" || s == "uint32") return Ply_type::UINT32;
  if(s == "float" || s == "float32") return Ply_type::FLOAT32;
  if(s == "double" || s == "float64") return Ply_type::FLOAT64;
  return Ply_type::NONE;
}

/// Size in bytes of a PLY scalar type.
inline std::size_t ply_size(Ply_type t)
{
  switch(t)
  {
    case Ply_type::INT8: case Ply_type::UINT8: return 1;
    case Ply_type::INT16: case Ply_type::UINT16: return 2;
    case Ply_type::INT32: case Ply_type::UINT32: case Ply_type::FLOAT32: return 4;
    case Ply_type::FLOAT64: return 8;
    case Ply_type::NONE: break;
  }
  return 0;
}

/// A property of a PLY element.
struct Ply_property
{
  std::string name;                    ///< property name
  Ply_type type = Ply_type::NONE;      ///< value type (of the items for a list)
  Ply_type count_type = Ply_type::NONE; ///< count type for a list, `NONE` for a scalar
};

/// An element of a PLY header.
struct Ply_element
{
  std::string name;                    ///< element name
  std::size_t count = 0;               ///< number of items
  std::vector<Ply_property> properties; ///< properties in file order
};

/// A PLY value: `integral` tells whether `i` (integer types) or `d` (floating types) holds it.
struct Ply_value
{
  double d = 0;       ///< value of a floating-point property
  long long i = 0;    ///< value of an integer property
  bool integral = false; ///< which member holds the value
};

/// Reads PLY values from the data section, ASCII or binary.
class Ply_value_reader
{
public:
  /// Reader of the data `[b, e)`; `format` is 0 for ASCII, 1 little endian, 2 big endian.
  Ply_value_reader(const char* b, const char* e, int format, std::size_t first_line)
    : text_(b, e), p_(b), end_(e), format_(format), line_offset_(first_line - 1)
  {
    const std::uint16_t one = 1;
    unsigned char byte = 0;
    std::memcpy(&byte, &one, 1);
    swap_ = (format == 1) ? (byte != 1) : (byte == 1);
  }

  /// Reads one value of type `t`; false with `error` set on failure.
  bool read(Ply_type t, Ply_value& v, std::string& error)
  {
    v.integral = (t != Ply_type::FLOAT32 && t != Ply_type::FLOAT64);
    if(format_ == 0)
    {
      const char* tb = nullptr;
      const char* te = nullptr;
      if(!text_.next_token(tb, te))
      {
        error = "file ends early";
        return false;
      }
      if(v.integral)
      {
        const Int_parse r = parse_integer(tb, te, v.i);
        long long lo = 0, hi = 0;
        range(t, lo, hi);
        if(r != Int_parse::OK || v.i < lo || v.i > hi)
        {
          error = "expected an integer of the declared type, found " + quote(tb, te);
          return false;
        }
      }
      else if(!parse_double(tb, te, v.d))
      {
        error = "expected a number, found " + quote(tb, te);
        return false;
      }
      return true;
    }
    const std::size_t n = ply_size(t);
    if(static_cast<std::size_t>(end_ - p_) < n)
    {
      error = "file ends early";
      return false;
    }
    unsigned char buf[8];
    std::memcpy(buf, p_, n);
    p_ += n;
    if(swap_)
      for(std::size_t k = 0; k < n / 2; ++k)
        std::swap(buf[k], buf[n - 1 - k]);
    switch(t)
    {
      case Ply_type::INT8:    { std::int8_t x;   std::memcpy(&x, buf, 1); v.i = x; break; }
      case Ply_type::UINT8:   { std::uint8_t x;  std::memcpy(&x, buf, 1); v.i = x; break; }
      case Ply_type::INT16:   { std::int16_t x;  std::memcpy(&x, buf, 2); v.i = x; break; }
      case Ply_type::UINT16:  { std::uint16_t x; std::memcpy(&x, buf, 2); v.i = x; break; }
      case Ply_type::INT32:   { std::int32_t x;  std::memcpy(&x, buf, 4); v.i = x; break; }
      case Ply_type::UINT32:  { std::uint32_t x; std::memcpy(&x, buf, 4); v.i = x; break; }
      case Ply_type::FLOAT32: { float x;         std::memcpy(&x, buf, 4); v.d = static_cast<double>(x); break; }
      case Ply_type::FLOAT64: { double x;        std::memcpy(&x, buf, 8); v.d = x; break; }
      case Ply_type::NONE: break;
    }
    return true;
  }

  /// Bytes (binary) left after the cursor.
  std::size_t bytes_left() const { return static_cast<std::size_t>(end_ - p_); }

  /// True if (ASCII) only blanks and comments remain.
  bool ascii_at_end() { return !text_.next_content_line(); }

  /// Where the reader is, for messages: "line N" in ASCII, "byte N" in binary.
  std::string where(const char* data_begin) const
  {
    if(format_ == 0)
      return "line " + std::to_string(text_.line() + line_offset_);
    return "byte " + std::to_string(static_cast<std::size_t>(p_ - data_begin));
  }

private:
  static void range(Ply_type t, long long& lo, long long& hi)
  {
    switch(t)
    {
      case Ply_type::INT8: lo = -128; hi = 127; return;
      case Ply_type::UINT8: lo = 0; hi = 255; return;
      case Ply_type::INT16: lo = -32768; hi = 32767; return;
      case Ply_type::UINT16: lo = 0; hi = 65535; return;
      case Ply_type::INT32: lo = -2147483648LL; hi = 2147483647LL; return;
      case Ply_type::UINT32: lo = 0; hi = 4294967295LL; return;
      default: lo = 0; hi = 0; return;
    }
  }

  Text_cursor text_;
  const char* p_;
  const char* end_;
  int format_;
  std::size_t line_offset_;
  bool swap_ = false;
};

/// The soup index for a PLY index value (`invalid_soup_index` if it cannot denote a vertex).
inline std::size_t ply_index(const Ply_value& v)
{
  if(v.integral)
    return v.i >= 0 ? static_cast<std::size_t>(v.i) : invalid_soup_index;
  if(std::isfinite(v.d) && v.d >= 0 && v.d < 9.0e18 && std::floor(v.d) == v.d)
    return static_cast<std::size_t>(v.d);
  return invalid_soup_index;
}

/// Parses PLY (ascii, binary_little_endian, binary_big_endian): the `vertex` element's `x`, `y`,
/// `z` and the `face` element's `vertex_indices` (or `vertex_index`) list; everything else is
/// skipped.
inline Status parse_ply(const char* b, const char* e, Polygon_soup& soup, std::string* detail)
{
  // ---- header
  const char* p = b;
  std::size_t line = 0;
  int format = -1;
  bool end_header = false;
  std::vector<Ply_element> elements;
  while(p != e)
  {
    const char* le = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(e - p)));
    const char* next = (le == nullptr) ? e : le + 1;
    if(le == nullptr)
      le = e;
    ++line;
    Text_cursor lc(p, le);
    p = next;
    std::vector<std::string> words;
    const char* tb = nullptr;
    const char* te = nullptr;
    while(lc.token_in_line(tb, te))
      words.push_back(std::string(tb, te));
    if(line == 1)
    {
      if(words.size() != 1 || words[0] != "ply")
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "missing 'ply' signature"));
      continue;
    }
    if(words.empty())
      continue;
    const std::string& key = words[0];
    if(key == "comment" || key == "obj_info")
      continue;
    if(key == "format")
    {
      if(words.size() < 2)
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "incomplete format line"));
      if(words[1] == "ascii") format = 0;
      else if(words[1] == "binary_little_endian") format = 1;
      else if(words[1] == "binary_big_endian") format = 2;
      else return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "unknown PLY format '" + words[1] + "'"));
    }
    else if(key == "element")
    {
      Ply_element el;
      if(words.size() != 3 || !parse_count(words[2].data(), words[2].data() + words[2].size(), el.count))
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "malformed element line"));
      el.name = words[1];
      elements.push_back(el);
    }
    else if(key == "property")
    {
      if(elements.empty())
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "property before any element"));
      Ply_property prop;
      if(words.size() == 5 && words[1] == "list")
      {
        prop.count_type = ply_type(words[2]);
        prop.type = ply_type(words[3]);
        prop.name = words[4];
        if(prop.count_type == Ply_type::NONE || prop.type == Ply_type::NONE ||
           prop.count_type == Ply_type::FLOAT32 || prop.count_type == Ply_type::FLOAT64)
          return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "unsupported list property types"));
      }
      else if(words.size() == 3)
      {
        prop.type = ply_type(words[1]);
        prop.name = words[2];
        if(prop.type == Ply_type::NONE)
          return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "unknown property type '" + words[1] + "'"));
      }
      else
        return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "malformed property line"));
      elements.back().properties.push_back(prop);
    }
    else if(key == "end_header")
    {
      end_header = true;
      break;
    }
    else
      return fail(Status::FILE_PARSE_ERROR, detail, at_line(line, "unknown header keyword '" + key + "'"));
  }
  if(!end_header)
    return fail(Status::FILE_PARSE_ERROR, detail, "the PLY header has no end_header");
  if(format < 0)
    return fail(Status::FILE_PARSE_ERROR, detail, "the PLY header has no format line");

  // ---- data
  const char* data = p;
  Ply_value_reader reader(p, e, format, line + 1);
  const std::size_t bytes = static_cast<std::size_t>(e - p);
  std::string error;
  Ply_value v;
  for(const Ply_element& el : elements)
  {
    const bool is_vertex = (el.name == "vertex" || el.name == "vertices");
    const bool is_face = (el.name == "face" || el.name == "faces");
    std::size_t ix = std::size_t(-1), iy = std::size_t(-1), iz = std::size_t(-1), ii = std::size_t(-1);
    for(std::size_t k = 0; k < el.properties.size(); ++k)
    {
      const Ply_property& pr = el.properties[k];
      if(pr.count_type == Ply_type::NONE)
      {
        if(pr.name == "x") ix = k;
        else if(pr.name == "y") iy = k;
        else if(pr.name == "z") iz = k;
      }
      else if(ii == std::size_t(-1) && (pr.name == "vertex_indices" || pr.name == "vertex_index"))
        ii = k;
    }
    if(is_vertex && (ix == std::size_t(-1) || iy == std::size_t(-1) || iz == std::size_t(-1)))
      return fail(Status::FILE_PARSE_ERROR, detail, "the PLY vertex element lacks an x, y or z property");
    if(is_face && ii == std::size_t(-1))
      return fail(Status::FILE_PARSE_ERROR, detail, "the PLY face element lacks a vertex_indices list");
    // the smallest number of bytes an item can take, to reserve no more than the file can hold
    std::size_t item_bytes = 0;
    for(const Ply_property& pr : el.properties)
      item_bytes += (format == 0) ? 2 : ply_size(pr.count_type == Ply_type::NONE ? pr.type : pr.count_type);
    const std::size_t max_items = (item_bytes == 0) ? el.count : bytes / item_bytes + 1;
    if(is_vertex)
      soup.points.reserve(soup.points.size() + (std::min)(el.count, max_items));
    if(is_face)
      soup.polygons.reserve(soup.polygons.size() + (std::min)(el.count, max_items));

    for(std::size_t item = 0; item < el.count; ++item)
    {
      std::array<double, 3> point = {{0, 0, 0}};
      std::vector<std::size_t> polygon;
      for(std::size_t k = 0; k < el.properties.size(); ++k)
      {
        const Ply_property& pr = el.properties[k];
        if(pr.count_type == Ply_type::NONE)
        {
          if(!reader.read(pr.type, v, error))
            return fail(Status::FILE_PARSE_ERROR, detail, reader.where(data) + ": " + error + " (element '" + el.name + "' " + std::to_string(item) + " of " + std::to_string(el.count) + ", property '" + pr.name + "')");
          if(is_vertex && (k == ix || k == iy || k == iz))
            point[k == ix ? 0 : (k == iy ? 1 : 2)] = v.integral ? static_cast<double>(v.i) : v.d;
        }
        else
        {
          if(!reader.read(pr.count_type, v, error))
            return fail(Status::FILE_PARSE_ERROR, detail, reader.where(data) + ": " + error + " (element '" + el.name + "' " + std::to_string(item) + " of " + std::to_string(el.count) + ", list '" + pr.name + "')");
          if(v.i < 0)
            return fail(Status::FILE_PARSE_ERROR, detail, reader.where(data) + ": negative list length");
          const std::size_t n = static_cast<std::size_t>(v.i);
          if(format != 0 && n * ply_size(pr.type) > reader.bytes_left())
            return fail(Status::FILE_PARSE_ERROR, detail, reader.where(data) + ": file ends early (element '" + el.name + "' " + std::to_string(item) + " of " + std::to_string(el.count) + ")");
          const bool keep = is_face && k == ii;
          if(keep)
            polygon.reserve((std::min)(n, std::size_t(64))); // n is not trusted before the items are read
          for(std::size_t j = 0; j < n; ++j)
          {
            if(!reader.read(pr.type, v, error))
              return fail(Status::FILE_PARSE_ERROR, detail, reader.where(data) + ": " + error + " (element '" + el.name + "' " + std::to_string(item) + " of " + std::to_string(el.count) + ", list '" + pr.name + "')");
            if(keep)
              polygon.push_back(ply_index(v));
          }
        }
      }
      if(is_vertex)
        soup.points.push_back(point);
      if(is_face)
        soup.polygons.push_back(std::move(polygon));
    }
  }
  if(format == 0 && !reader.ascii_at_end())
    return fail(Status::FILE_PARSE_ERROR, detail, reader.where(data) + ": unexpected data after the last element");
  return Status::OK;
}

// ------------------------------------------------------------------------------------------------
// STL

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

reads the polygon soup stored in the file `filename`, exactly as stored.

The format is chosen by the extension, case-insensitively: `.off` (ASCII OFF, with the optional
`[ST][C][N][4][n]OFF` keyword), `.obj` (Wavefront OBJ: `v` and `f` lines; `f` entries `i`, `i/t`,
`i/t/n`, `i//n` and negative relative indices; all other lines are ignored), `.ply` (ASCII and
binary PLY: the `x y z` of the `vertex` element and the `vertex_indices` list of the `face`
element) and `.stl` (ASCII and binary STL), each optionally followed by `.gz` (gzip-compressed;
requires linking zlib).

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

  Polygon_soup result;
  const char* b = contents.data();
  const char* e = b + contents.size();
  std::string message;
  switch(format)
  {
    case internal::Mesh_format::OFF: s = internal::parse_off(b, e, result, &message); break;
    case internal::Mesh_format::OBJ: s = internal::parse_obj(b, e, result, &message); break;
    case internal::Mesh_format::PLY: s = internal::parse_ply(b, e, result, &message); break;
    case internal::Mesh_format::STL: s = internal::parse_stl(b, e, result, &message); break;
    case internal::Mesh_format::UNKNOWN: break;
  }
  if(s != Status::OK)
    return internal::fail(s, detail, message);
  std::swap(soup, result);
  if(detail != nullptr)
    detail->clear();
  return Status::OK;
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_READ_POLYGON_SOUP_H
