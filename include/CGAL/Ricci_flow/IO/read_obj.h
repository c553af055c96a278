// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_READ_OBJ_H
#define CGAL_RICCI_FLOW_IO_READ_OBJ_H

/// \file read_obj.h
/// Reading Wavefront OBJ from a buffer into a `Polygon_soup`, exactly as stored;
/// `read_polygon_soup.h` reads `.obj` files (and `.obj.gz`) with it.

#include <CGAL/Ricci_flow/Polygon_soup.h>
#include <CGAL/Ricci_flow/Status.h>
#include <CGAL/Ricci_flow/IO/internal/text_cursor.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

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

} // namespace internal
/// \endcond

/*!
\ingroup PkgRicciFlowRef

reads the Wavefront OBJ data in the buffer `[begin, end)` (the contents of an `.obj` file, not
compressed) into `soup`, exactly as stored: the `v x y z` lines (values after z are ignored) and
the `f` (and `fo`) lines, whose entries `i`, `i/t`, `i/t/n` and `i//n` give the vertex index i
(1-based, or negative: relative to the vertices read so far, -1 the last one), stored 0-based; an
index that cannot denote any vertex (`0`, a relative index before the first vertex) becomes
`std::numeric_limits<std::size_t>::max()`. All other lines (`vt`, `vn`, `g`, `o`, `s`, `l`, `usemtl`,
...) are ignored; `#` starts a comment and a backslash at the end of a line continues it.

\param begin, end the buffer
\param soup receives the soup; it is replaced on success and left unchanged on failure
\param detail if not null, receives a short message on failure (for example
       `"line 3: expected 3 coordinates"`); cleared on success

\returns `Status::OK`, or `Status::FILE_PARSE_ERROR` if a `v` or `f` line is malformed.

\sa `read_polygon_soup()`, which reads `.obj` and `.obj.gz` files with it
*/
inline Status read_obj(const char* begin, const char* end, Polygon_soup& soup, std::string* detail = nullptr)
{
  return internal::read_soup_buffer(internal::parse_obj, begin, end, soup, detail);
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_READ_OBJ_H
