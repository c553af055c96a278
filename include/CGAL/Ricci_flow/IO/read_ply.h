// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_READ_PLY_H
#define CGAL_RICCI_FLOW_IO_READ_PLY_H

/// \file read_ply.h
/// Reading PLY (ASCII, binary little and big endian) from a buffer into a `Polygon_soup`, exactly
/// as stored; `read_polygon_soup.h` reads `.ply` files (and `.ply.gz`) with it.

#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/IO/internal/text_cursor.h>

#include <algorithm>
#include <array>
#include <cmath>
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

/// Reads the PLY header of `[b, e)`: its `elements` with their properties, its `format` (0
/// ascii, 1 binary_little_endian, 2 binary_big_endian), where the data start (`p`) and the number
/// of the `end_header` line (`line`).
inline Status parse_ply_header(const char* b, const char* e, std::vector<Ply_element>& elements, int& format,
                               const char*& p, std::size_t& line, std::string* detail)
{
  p = b;
  line = 0;
  format = -1;
  bool end_header = false;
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
  return Status::OK;
}

/// Reads the data section `[p, e)` of a PLY file (`format` and `elements` from its header, whose
/// last line is `line`): the `vertex` element's `x`, `y`, `z` and the `face` element's
/// `vertex_indices` (or `vertex_index`) list; everything else is skipped.
inline Status parse_ply_data(const char* p, const char* e, int format, std::size_t line,
                             const std::vector<Ply_element>& elements, Polygon_soup& soup, std::string* detail)
{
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

/// Parses PLY (ascii, binary_little_endian, binary_big_endian): the `vertex` element's `x`, `y`,
/// `z` and the `face` element's `vertex_indices` (or `vertex_index`) list; everything else is
/// skipped.
inline Status parse_ply(const char* b, const char* e, Polygon_soup& soup, std::string* detail)
{
  std::vector<Ply_element> elements;
  int format = -1;
  const char* p = b;
  std::size_t line = 0;
  const Status s = parse_ply_header(b, e, elements, format, p, line, detail);
  if(s != Status::OK)
    return s;
  return parse_ply_data(p, e, format, line, elements, soup, detail);
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgRicciFlowRef

reads the PLY data in the buffer `[begin, end)` (the contents of a `.ply` file, not compressed)
into `soup`, exactly as stored: `ascii`, `binary_little_endian` or `binary_big_endian`; the `x`,
`y`, `z` properties of the `vertex` element (of any scalar type) and the `vertex_indices` (or
`vertex_index`) list of the `face` element (any integer count type, any item type; an index that
cannot denote a vertex, negative or not an integer, becomes
`std::numeric_limits<std::size_t>::max()`); every other element and property is read and skipped.

\param begin, end the buffer
\param soup receives the soup; it is replaced on success and left unchanged on failure
\param detail if not null, receives a short message on failure (for example
       `"byte 120: file ends early (element 'face' 3 of 12)"`); cleared on success

\returns `Status::OK`, or `Status::FILE_PARSE_ERROR` if the header or the data are malformed or
truncated (an ASCII value out of its type's range, data after the last element).

\sa `read_polygon_soup()`, which reads `.ply` and `.ply.gz` files with it
*/
inline Status read_ply(const char* begin, const char* end, Polygon_soup& soup, std::string* detail = nullptr)
{
  return internal::read_soup_buffer(internal::parse_ply, begin, end, soup, detail);
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_READ_PLY_H
