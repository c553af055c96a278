// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_WRITE_SVG_H
#define CGAL_RICCI_FLOW_IO_WRITE_SVG_H

/// \file write_svg.h
/// SVG drawings of planar layouts and circle packings: a small drawing in world coordinates
/// (x right, y up) fitted into the picture when written, and the writers of layouts built on it.

#include <CGAL/Ricci_flow/Image.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/Status.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/*!
\ingroup PkgRicciFlowRef
How an element of an `Svg_drawing` is drawn: SVG colours (`#rrggbb` or `none`), the stroke width
in pixels of the written picture, and the opacity.
*/
struct Svg_style
{
  std::string stroke = "#333333"; ///< the outline's colour, or "none"
  double stroke_width = 1;        ///< in pixels of the written picture
  std::string fill = "none";      ///< the inside's colour, or "none"
  double opacity = 1;             ///< of the whole element
};

/// the SVG colour `#rrggbb` of `c`
inline std::string svg_color(const Rgb8& c)
{
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c[0], c[1], c[2]);
  return b;
}

/*!
\ingroup PkgRicciFlowRef
A drawing in world coordinates (x right, y up) made of polygons, polylines, circles, circular arcs
and text, written as a well-formed SVG 1.1 document whose picture holds the bounding box of the
content (scaled uniformly, y flipped, with a margin). Strokes keep their width in pixels whatever
the scale, since the coordinates are transformed when written.
*/
class Svg_drawing
{
public:
  /// a closed polygon
  void add_polygon(const std::vector<std::array<double, 2> >& points, const Svg_style& style)
  { add(Element{Element::POLYGON, points, 0, false, std::string(), style}); }
  /// an open polyline
  void add_polyline(const std::vector<std::array<double, 2> >& points, const Svg_style& style)
  { add(Element{Element::POLYLINE, points, 0, false, std::string(), style}); }
  /// the circle of centre `c` and radius `r`
  void add_circle(const std::array<double, 2>& c, double r, const Svg_style& style)
  {
    add(Element{Element::CIRCLE, {c}, r, false, std::string(), style});
    grow({{c[0] - r, c[1] - r}}); grow({{c[0] + r, c[1] + r}});
  }
  /// the minor arc of the circle of radius `r` from `p` to `q`, turning counter-clockwise in the
  /// world (y up) when `counterclockwise`
  void add_arc(const std::array<double, 2>& p, const std::array<double, 2>& q, double r, bool counterclockwise, const Svg_style& style)
  { add(Element{Element::ARC, {p, q}, r, counterclockwise, std::string(), style}); }
  /// `text` with its baseline starting at `p`, `size` pixels high
  void add_text(const std::array<double, 2>& p, const std::string& text, double size, const std::string& colour = "#000000")
  {
    Svg_style s; s.fill = colour; s.stroke = "none"; s.stroke_width = size;
    add(Element{Element::TEXT, {p}, 0, false, text, s});
  }
  /// a title (the document's `<title>`, which viewers show as a tooltip)
  void set_title(const std::string& t) { title_ = t; }
  /// true when nothing was drawn
  bool empty() const { return elements_.empty(); }

  /// the document, `width` pixels wide (the height follows the content's aspect ratio)
  std::string str(double width = 800, double margin = 10) const
  {
    double lo[2] = {lo_[0], lo_[1]}, hi[2] = {hi_[0], hi_[1]};
    if(elements_.empty()) { lo[0] = lo[1] = 0; hi[0] = hi[1] = 1; }
    double wx = hi[0] - lo[0], wy = hi[1] - lo[1];
    if(!(wx > 0)) wx = (wy > 0 ? wy : 1);
    if(!(wy > 0)) wy = wx;
    const double s = (width - 2 * margin) / (std::max)(wx, wy);
    const double W = width, H = std::ceil(wy * s + 2 * margin);
    const double ox = margin + 0.5 * ((width - 2 * margin) - wx * s);
    auto X = [&](double x) { return ox + (x - lo[0]) * s; };
    auto Y = [&](double y) { return H - margin - (y - lo[1]) * s; };
    std::string o;
    o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(W) + "\" height=\"" + num(H) +
         "\" viewBox=\"0 0 " + num(W) + " " + num(H) + "\">\n";
    if(!title_.empty()) o += "<title>" + escape(title_) + "</title>\n";
    o += "<rect x=\"0\" y=\"0\" width=\"" + num(W) + "\" height=\"" + num(H) + "\" fill=\"#ffffff\"/>\n";
    for(const Element& e : elements_) {
      std::string a = " stroke=\"" + e.style.stroke + "\" stroke-width=\"" + num(e.style.stroke_width) + "\" fill=\"" + e.style.fill + "\"";
      if(e.style.opacity < 1) a += " opacity=\"" + num(e.style.opacity) + "\"";
      a += " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
      switch(e.kind) {
        case Element::POLYGON:
        case Element::POLYLINE: {
          o += e.kind == Element::POLYGON ? "<polygon points=\"" : "<polyline points=\"";
          for(std::size_t i = 0; i < e.points.size(); ++i) o += (i ? " " : "") + num(X(e.points[i][0])) + "," + num(Y(e.points[i][1]));
          o += "\"" + a + "/>\n";
          break;
        }
        case Element::CIRCLE:
          o += "<circle cx=\"" + num(X(e.points[0][0])) + "\" cy=\"" + num(Y(e.points[0][1])) + "\" r=\"" + num(e.radius * s) + "\"" + a + "/>\n";
          break;
        case Element::ARC:
          // y flips: a counter-clockwise turn in the world is the sweep flag 0 in SVG
          o += "<path d=\"M " + num(X(e.points[0][0])) + " " + num(Y(e.points[0][1])) + " A " + num(e.radius * s) + " " +
               num(e.radius * s) + " 0 0 " + (e.ccw ? "0" : "1") + " " + num(X(e.points[1][0])) + " " + num(Y(e.points[1][1])) +
               "\"" + a + "/>\n";
          break;
        case Element::TEXT:
          o += "<text x=\"" + num(X(e.points[0][0])) + "\" y=\"" + num(Y(e.points[0][1])) + "\" font-family=\"sans-serif\" font-size=\"" +
               num(e.style.stroke_width) + "\" fill=\"" + e.style.fill + "\">" + escape(e.text) + "</text>\n";
          break;
      }
    }
    o += "</svg>\n";
    return o;
  }

  /// writes the document (see `str()`); `Status::OK` or `Status::FILE_NOT_WRITABLE`
  Status write(const std::string& filename, double width = 800) const
  {
    const std::string s = str(width);
    std::FILE* f = std::fopen(filename.c_str(), "wb");
    if(f == nullptr) return Status::FILE_NOT_WRITABLE;
    const bool ok = std::fwrite(s.data(), 1, s.size(), f) == s.size();
    if(std::fclose(f) != 0 || !ok) { std::remove(filename.c_str()); return Status::FILE_NOT_WRITABLE; }
    return Status::OK;
  }

  /// `s` with the XML special characters escaped
  static std::string escape(const std::string& s)
  {
    std::string o;
    for(char c : s) {
      if(c == '&') o += "&amp;"; else if(c == '<') o += "&lt;"; else if(c == '>') o += "&gt;";
      else if(c == '"') o += "&quot;"; else if((unsigned char)(c) >= 0x20 || c == '\n' || c == '\t') o += c;
    }
    return o;
  }

private:
  struct Element
  {
    enum Kind { POLYGON, POLYLINE, CIRCLE, ARC, TEXT } kind;
    std::vector<std::array<double, 2> > points;
    double radius;
    bool ccw;
    std::string text;
    Svg_style style;
  };
  void grow(const std::array<double, 2>& p)
  {
    if(!std::isfinite(p[0]) || !std::isfinite(p[1])) return;
    if(!have_box_) { lo_[0] = hi_[0] = p[0]; lo_[1] = hi_[1] = p[1]; have_box_ = true; return; }
    lo_[0] = (std::min)(lo_[0], p[0]); hi_[0] = (std::max)(hi_[0], p[0]);
    lo_[1] = (std::min)(lo_[1], p[1]); hi_[1] = (std::max)(hi_[1], p[1]);
  }
  void add(const Element& e)
  {
    for(const auto& p : e.points) grow(p);
    elements_.push_back(e);
  }
  /// a coordinate with 3 decimals (non-finite: 0)
  static std::string num(double x)
  {
    if(!std::isfinite(x)) x = 0;
    char b[48];
    std::snprintf(b, sizeof b, "%.3f", x);
    std::string s = b;
    while(!s.empty() && s.back() == '0') s.pop_back();
    if(!s.empty() && s.back() == '.') s.pop_back();
    if(s == "-0") s = "0";
    return s;
  }
  std::vector<Element> elements_;
  std::string title_;
  double lo_[2] = {0, 0}, hi_[2] = {0, 0};
  bool have_box_ = false;
};

/*!
\ingroup PkgRicciFlowRef
What `write_layout_svg()` draws besides the triangles.
*/
struct Layout_svg_options
{
  std::vector<Rgb8> face_colors;         ///< per face of the triangulation (empty: no fill)
  std::string edge_color = "#555555";    ///< the interior edges (empty: not drawn)
  double edge_width = 0.4;               ///< pixels
  std::string boundary_color = "#000000"; ///< the boundary of the layout, cut edges included
  double boundary_width = 1.5;           ///< pixels
  bool unit_circle = false;              ///< also draw the unit circle (the Riemann map's target)
  /// polylines over the layout (level lines in the layout's coordinates), each with its style
  std::vector<std::pair<std::vector<std::array<double, 2> >, Svg_style> > polylines;
  std::string title;                     ///< the document's title
  double width = 800;                    ///< pixels
};

/*!
\ingroup PkgRicciFlowRef
draws the planar layout `corner_uv` (one point per corner, that is per halfedge, of `tri`: a
`Parameterization_result::input_corner_uv` or `corner_uv`) into the SVG drawing `d`: faces filled
with `options.face_colors`, every edge once (an edge whose two sides are laid out apart, a cut,
counts as boundary on both sides), then the polylines and the unit circle.
*/
inline void draw_layout(Svg_drawing& d, const Intrinsic_triangulation& tri, const std::vector<std::array<double, 2> >& corner_uv,
                        const Layout_svg_options& options)
{
  typedef Intrinsic_triangulation Itr;
  typedef Itr::Index Index;
  if(options.face_colors.size() == tri.number_of_faces())
    for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
      Svg_style s;
      s.fill = svg_color(options.face_colors[f]);
      s.stroke = s.fill;
      s.stroke_width = 0.3; // hides the hairline seams between filled faces
      d.add_polygon({corner_uv[3 * f], corner_uv[3 * f + 1], corner_uv[3 * f + 2]}, s);
    }
  Svg_style interior, boundary;
  interior.stroke = options.edge_color; interior.stroke_width = options.edge_width;
  boundary.stroke = options.boundary_color; boundary.stroke_width = options.boundary_width;
  for(int pass = 0; pass < 2; ++pass)
    for(Index h = 0; h < Index(tri.number_of_halfedges()); ++h) {
      const Index t = tri.twin(h);
      const bool cut = t == Itr::null() || corner_uv[h] != corner_uv[Itr::next(t)] || corner_uv[Itr::next(h)] != corner_uv[t];
      if(pass == 0 && (cut || options.edge_color.empty() || h > t)) continue;
      if(pass == 1 && !cut) continue;
      d.add_polyline({corner_uv[h], corner_uv[Itr::next(h)]}, pass == 0 ? interior : boundary);
    }
  for(const auto& p : options.polylines) d.add_polyline(p.first, p.second);
  if(options.unit_circle) {
    Svg_style s; s.stroke = "#2060c0"; s.stroke_width = 1;
    d.add_circle({{0.0, 0.0}}, 1.0, s);
  }
}

/*!
\ingroup PkgRicciFlowRef
writes the planar layout `corner_uv` of `tri` as an SVG file (`draw_layout()`).
\returns `Status::OK` or `Status::FILE_NOT_WRITABLE`
*/
inline Status write_layout_svg(const std::string& filename, const Intrinsic_triangulation& tri,
                               const std::vector<std::array<double, 2> >& corner_uv,
                               const Layout_svg_options& options = Layout_svg_options())
{
  Svg_drawing d;
  d.set_title(options.title);
  draw_layout(d, tri, corner_uv, options);
  return d.write(filename, options.width);
}

/*!
\ingroup PkgRicciFlowRef
writes a circle packing as an SVG file: the circle of every vertex (centre `centres[v]`, radius
`radii[v]`; a radius that is not positive and finite is skipped) in `circle_color`, and, when
`tri` is given, the edges between the centres (the packing's triangulation) in `edge_color`.
\returns `Status::OK` or `Status::FILE_NOT_WRITABLE`
*/
inline Status write_circle_packing_svg(const std::string& filename, const std::vector<std::array<double, 2> >& centres,
                                       const std::vector<double>& radii, const Intrinsic_triangulation* tri = nullptr,
                                       const std::string& circle_color = "#c03030", const std::string& edge_color = "#808080",
                                       const std::string& title = "", double width = 800)
{
  typedef Intrinsic_triangulation::Index Index;
  Svg_drawing d;
  d.set_title(title);
  if(tri != nullptr) {
    Svg_style e; e.stroke = edge_color; e.stroke_width = 0.5;
    for(Index ed = 0; ed < Index(tri->number_of_edges()); ++ed) {
      const Index h = tri->edge_halfedge(ed);
      d.add_polyline({centres[tri->origin(h)], centres[tri->target(h)]}, e);
    }
  }
  Svg_style c; c.stroke = circle_color; c.stroke_width = 0.8;
  for(std::size_t v = 0; v < centres.size() && v < radii.size(); ++v)
    if(radii[v] > 0 && std::isfinite(radii[v])) d.add_circle(centres[v], radii[v], c);
  return d.write(filename, width);
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_WRITE_SVG_H
