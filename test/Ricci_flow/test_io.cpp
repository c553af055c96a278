// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

// Tests of the IO headers: read_polygon_soup() on every format (plain and .gz) and the buffer
// reader of each format (read_off(), read_obj(), read_ply(), read_stl()) on the same data, the
// robustness cases, write_textured_obj() round trips; `--part corpus` reads
// every file of the mesh corpus (../shared/meshes or $RICCI_FLOW_SHARED_MESHES) with the vertex
// and face counts of its INDEX.md, and checks that INDEX.md lists every mesh file on disk.
//
// Build: g++ -std=c++17 -I<repo>/include -I<repo>/test/Ricci_flow/include test_io.cpp -lz   (zlib is needed for .gz)

#include <CGAL/Ricci_flow/IO/read_polygon_soup.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <zlib.h>

#include "ricci_flow_test.h"

#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace RF = CGAL::Ricci_flow;
namespace RIO = CGAL::Ricci_flow::IO;
namespace fs = std::filesystem;
using RF::Status;

static const std::size_t BAD = (std::numeric_limits<std::size_t>::max)();

// ---------------------------------------------------------------------------------------------
// helpers

static fs::path tmp_dir;

static std::string tmp(const std::string& name) { return (tmp_dir / name).string(); }

static void write_file(const std::string& path, const std::string& data)
{
  std::ofstream f(path, std::ios::binary);
  f.write(data.data(), static_cast<std::streamsize>(data.size()));
}

static void write_gz(const std::string& path, const std::string& data)
{
  gzFile f = gzopen(path.c_str(), "wb9");
  if(f == nullptr) return;
  if(!data.empty())
    gzwrite(f, data.data(), static_cast<unsigned int>(data.size()));
  gzclose(f);
}

static std::string read_text(const std::string& path)
{
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct Read_result
{
  Status status;
  RF::Polygon_soup soup;
  std::string detail;
};

static Read_result read(const std::string& path)
{
  Read_result r;
  r.status = RIO::read_polygon_soup(path, r.soup, &r.detail);
  return r;
}

/// the soups are the same, coordinates bit for bit
static bool same_soup(const RF::Polygon_soup& a, const RF::Polygon_soup& b)
{
  bool same = a.points.size() == b.points.size() && a.polygons == b.polygons;
  for(std::size_t i = 0; same && i < a.points.size(); ++i)
    for(int k = 0; k < 3; ++k)
      if(std::memcmp(&a.points[i][k], &b.points[i][k], sizeof(double)) != 0)
        same = false;
  return same;
}

/// the buffer reader of the format that the extension of `name` names (IO/read_off.h, ...)
static Status read_buffer(const std::string& name, const std::string& data, RF::Polygon_soup& soup, std::string* detail)
{
  std::string ext = fs::path(name).extension().string();
  for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const char* b = data.data();
  const char* e = b + data.size();
  if(ext == ".off") return RIO::read_off(b, e, soup, detail);
  if(ext == ".obj") return RIO::read_obj(b, e, soup, detail);
  if(ext == ".ply") return RIO::read_ply(b, e, soup, detail);
  if(ext == ".stl") return RIO::read_stl(b, e, soup, detail);
  RF_CHECK_MSG(false, name + ": no buffer reader for its extension");
  return Status::UNSUPPORTED_FILE_FORMAT;
}

/// writes `data` as `name` and `name.gz`, reads both, checks they agree with each other and with
/// the format's buffer reader on `data` (which replaces the soup only on success), and returns the
/// plain one.
static Read_result read_both(const std::string& name, const std::string& data)
{
  write_file(tmp(name), data);
  write_gz(tmp(name + ".gz"), data);
  Read_result a = read(tmp(name));
  Read_result b = read(tmp(name + ".gz"));
  RF_CHECK_MSG(a.status == b.status, name);
  RF_CHECK_MSG(a.soup.points.size() == b.soup.points.size(), name);
  RF_CHECK_MSG(a.soup.polygons == b.soup.polygons, name);
  RF_CHECK_MSG(same_soup(a.soup, b.soup), name);
  Read_result c;
  c.soup.points.push_back({{7, 7, 7}});
  c.detail = "untouched";
  c.status = read_buffer(name, data, c.soup, &c.detail);
  RF_CHECK_MSG(c.status == a.status && c.detail == a.detail, name + ": the buffer reader: " + c.detail);
  if(c.status == Status::OK) RF_CHECK_MSG(same_soup(c.soup, a.soup), name + ": the buffer reader's soup");
  else RF_CHECK_MSG(c.soup.points.size() == 1 && c.soup.polygons.empty(), name + ": the buffer reader changed the soup on failure");
  return a;
}

static bool point_is(const std::array<double, 3>& p, double x, double y, double z)
{
  return p[0] == x && p[1] == y && p[2] == z;
}

static std::vector<std::size_t> poly(std::initializer_list<std::size_t> l) { return std::vector<std::size_t>(l); }

// little / big endian binary writers
template <typename T>
static void put_le(std::string& s, T v)
{
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  if(first != 1)
    for(std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  s.append(reinterpret_cast<const char*>(b), sizeof(T));
}

template <typename T>
static void put_be(std::string& s, T v)
{
  std::string t;
  put_le(t, v);
  s.append(t.rbegin(), t.rend());
}

// ---------------------------------------------------------------------------------------------
// tests

static void test_off()
{
  // comments, blank lines, a quad, an unreferenced and a duplicate vertex, extra values (colours)
  Read_result r = read_both("basic.off",
    "OFF\n# a comment\n\n6 3 0\n0 0 0\n1 0 0  # trailing comment\n1 1 0\n0 1 0\n0 0 0\n9 9 9\n"
    "3 0 1 2\n4 0 1 2 3 255 0 0\n3 2 3 0\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 6);
  RF_CHECK(r.soup.polygons.size() == 3);
  RF_CHECK(r.soup.polygons.size() == 3 && r.soup.polygons[1] == poly({0, 1, 2, 3}));
  RF_CHECK(r.soup.points.size() == 6 && point_is(r.soup.points[4], 0, 0, 0) && point_is(r.soup.points[5], 9, 9, 9));
  RF_CHECK(r.detail.empty());

  // counts on the keyword line, CRLF, no final newline
  r = read_both("sameline.off", "OFF 3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 3 && r.soup.polygons.size() == 1 && r.soup.polygons[0] == poly({0, 1, 2}));

  // no keyword; edge count omitted; + signs, exponents
  r = read_both("nokeyword.off", "3 1\n+1e0 -2.5E-1 0.1\n1 0 0\n0 1 0\n3 0 1 2\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 3 && point_is(r.soup.points[0], 1.0, -0.25, 0.1));

  // COFF with vertex colours, NOFF with normals
  r = read_both("coff.off", "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 3 && point_is(r.soup.points[2], 0, 1, 0));
  r = read_both("noff.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);

  // homogeneous coordinates
  r = read_both("4off.off", "4OFF\n3 1 0\n2 4 6 2\n1 0 0 1\n0 1 0 1\n3 0 1 2\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 3 && point_is(r.soup.points[0], 1, 2, 3));

  // full precision
  r = read_both("precision.off", "OFF\n1 0 0\n0.1 0.30000000000000004 1.7976931348623157e308\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 1 && point_is(r.soup.points[0], 0.1, 0.30000000000000004, 1.7976931348623157e308));

  // out-of-range and negative indices are kept
  r = read_both("badindex.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n3 0 -1 2\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.polygons.size() == 2 && r.soup.polygons[0] == poly({0, 1, 7}) && r.soup.polygons[1] == poly({0, BAD, 2}));

  // NaN / inf / overflow
  r = read_both("nan.off", "OFF\n4 1 0\nnan 0 0\n0 inf 0\n0 0 -inf\n1e999 -1e999 1e-999\n3 0 1 2\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 4 && std::isnan(r.soup.points[0][0]) && std::isinf(r.soup.points[1][1]) &&
        r.soup.points[2][2] == -std::numeric_limits<double>::infinity() &&
        r.soup.points[3][0] == std::numeric_limits<double>::infinity() &&
        r.soup.points[3][1] == -std::numeric_limits<double>::infinity() && r.soup.points[3][2] == 0);

  // empty
  r = read_both("empty.off", "OFF\n0 0 0\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.empty() && r.soup.polygons.empty());
  r = read_both("emptyfile.off", "");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.empty() && r.soup.polygons.empty());

  // parse errors
  const char* bad[] = {
    "OFF\n8 12 0\n0 0 0\n1 0 0\n",                                  // truncated vertices
    "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",                  // truncated faces
    "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n",                    // 2 coordinates
    "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",                  // garbage coordinate
    "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n",                    // face with too few indices
    "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n",                // non-integer index
    "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",         // more faces than declared
    "OFF\n-3 1 0\n",                                                // negative count
    "OFF\n3\n",                                                     // missing face count
    "XOFF\n3 1 0\n",                                                // unknown keyword
    "hello\n",                                                      // not OFF
    "OFF BINARY\n",                                                 // binary OFF without its counts
  };
  int k = 0;
  for(const char* text : bad)
  {
    const std::string name = "bad" + std::to_string(k++) + ".off";
    r = read_both(name, text);
    RF_CHECK_MSG(r.status == Status::FILE_PARSE_ERROR, name);
    RF_CHECK_MSG(!r.detail.empty(), name);
  }
  r = read(tmp("bad0.off"));
  RF_CHECK_MSG(r.detail.find("file ends") != std::string::npos, r.detail);
  r = read(tmp("bad2.off"));
  RF_CHECK_MSG(r.detail.find("line 4") != std::string::npos, r.detail);
}

static void test_obj()
{
  Read_result r = read_both("slashes.obj",
    "# comment\nmtllib x.mtl\no thing\ng group\nusemtl m\ns 1\n"
    "v 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\nv\t0\t1\t0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nvp 0.5\n"
    "f 1 2 3\nf 1/1 2/2 3/3\nf 1/1/1 2/2/1 3/3/1\nf 1//1 3//1 4//1\n"
    "f\t1/1\t3/3\t4/1\n"
    "f -4 -3 -2\nf -4/-3/-1 -2/-2/-1 -1/-1/-1\n"
    "l 1 2\np 1\n"
    "f 1 2 3 4\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 4);
  RF_CHECK(r.soup.polygons.size() == 8);
  if(r.soup.polygons.size() == 8)
  {
    RF_CHECK(r.soup.polygons[0] == poly({0, 1, 2}));
    RF_CHECK(r.soup.polygons[1] == poly({0, 1, 2}));
    RF_CHECK(r.soup.polygons[2] == poly({0, 1, 2}));
    RF_CHECK(r.soup.polygons[3] == poly({0, 2, 3}));
    RF_CHECK(r.soup.polygons[4] == poly({0, 2, 3}));
    RF_CHECK(r.soup.polygons[5] == poly({0, 1, 2}));
    RF_CHECK(r.soup.polygons[6] == poly({0, 2, 3}));
    RF_CHECK(r.soup.polygons[7] == poly({0, 1, 2, 3}));
  }
  RF_CHECK(r.soup.points.size() == 4 && point_is(r.soup.points[3], 0, 1, 0));

  // relative indices refer to the vertices read so far
  r = read_both("relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -1 -2 -3\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.polygons.size() == 2 && r.soup.polygons[0] == poly({0, 1, 2}) && r.soup.polygons[1] == poly({3, 2, 1}));

  // out-of-range indices kept; 0 and relative-before-first stored as invalid
  r = read_both("badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\nf 0 1 2\nf -4 1 2\nf 99999999999999999999 1 2\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.polygons.size() == 4 && r.soup.polygons[0] == poly({0, 1, 8}) && r.soup.polygons[1] == poly({BAD, 0, 1}) &&
        r.soup.polygons[2] == poly({BAD, 0, 1}) && r.soup.polygons[3] == poly({BAD, 0, 1}));

  // NaN coordinates, CRLF, line continuation, unreferenced vertex
  r = read_both("nan.obj", "v nan 0 0\r\nv 1 -inf 0\r\nv 0 1 0\r\nv 7 7 7\r\nf 1 2 \\\r\n 3\r\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 4 && std::isnan(r.soup.points[0][0]) && std::isinf(r.soup.points[1][1]));
  RF_CHECK(r.soup.polygons.size() == 1 && r.soup.polygons[0] == poly({0, 1, 2}));

  r = read_both("empty.obj", "# nothing\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.empty() && r.soup.polygons.empty());

  const char* bad[] = {
    "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",       // 2 coordinates
    "v 0 0 0\nv 1 0 zero\nv 0 1 0\nf 1 2 3\n",  // garbage coordinate
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n",     // garbage index
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/a 2 3\n",   // garbage texture index
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf\n",           // face without indices
  };
  int k = 0;
  for(const char* text : bad)
  {
    const std::string name = "bad" + std::to_string(k++) + ".obj";
    r = read_both(name, text);
    RF_CHECK_MSG(r.status == Status::FILE_PARSE_ERROR, name);
    RF_CHECK_MSG(!r.detail.empty(), name);
  }
  r = read(tmp("bad0.obj"));
  RF_CHECK_MSG(r.detail.find("line 1") != std::string::npos, r.detail);
}

// binary OFF (Geomview): big-endian int32 counts and indices, float32 coordinates, optional
// per-vertex normal (N), colour (C, 4 floats) and texture (ST, 2 floats), per-face colours
static std::string binary_off(const std::string& keyword, const std::vector<std::array<double, 3> >& pts,
                              const std::vector<std::vector<std::int32_t> >& faces, std::size_t extra_vertex_floats,
                              std::size_t face_colours, std::int32_t dimension = 0)
{
  std::string s = keyword + "\n";
  if(dimension != 0) put_be<std::int32_t>(s, dimension);
  put_be<std::int32_t>(s, std::int32_t(pts.size()));
  put_be<std::int32_t>(s, std::int32_t(faces.size()));
  put_be<std::int32_t>(s, 0);
  for(const auto& p : pts) {
    for(double x : p) put_be<float>(s, float(x));
    for(std::size_t k = 0; k < extra_vertex_floats; ++k) put_be<float>(s, 0.25f);
  }
  for(const auto& f : faces) {
    put_be<std::int32_t>(s, std::int32_t(f.size()));
    for(std::int32_t i : f) put_be<std::int32_t>(s, i);
    put_be<std::int32_t>(s, std::int32_t(face_colours));
    for(std::size_t k = 0; k < face_colours; ++k) put_be<float>(s, 0.5f);
  }
  return s;
}

static void test_binary_off()
{
  // coordinates that float32 holds exactly, and one it rounds (0.1)
  const std::vector<std::array<double, 3> > pts = {{{0, 0, 0}}, {{1, 0, 0}}, {{0.5, 2, -3.25}}, {{0.1, 1e-3, 7}}};
  const std::vector<std::vector<std::int32_t> > faces = {{0, 1, 2}, {0, 2, 3}, {1, 3, 2, 0}};
  struct Variant { const char* keyword; std::size_t extra, colours; };
  for(const Variant& v : {Variant{"OFF BINARY", 0, 0}, Variant{"NOFF BINARY", 3, 0}, Variant{"COFF BINARY", 4, 3},
                          Variant{"STOFF BINARY", 2, 4}, Variant{"STCNOFF BINARY", 9, 1}}) {
    const std::string name = std::string("binary_") + v.keyword;
    Read_result r = read_both(name.substr(0, name.find(' ')) + ".off", binary_off(v.keyword, pts, faces, v.extra, v.colours));
    RF_CHECK_MSG(r.status == Status::OK, name + ": " + r.detail);
    RF_CHECK_MSG(r.soup.points.size() == pts.size() && r.soup.polygons.size() == faces.size(), name);
    bool same = r.soup.points.size() == pts.size();
    for(std::size_t i = 0; same && i < pts.size(); ++i)
      for(int k = 0; k < 3; ++k) same = same && r.soup.points[i][std::size_t(k)] == double(float(pts[i][std::size_t(k)]));
    RF_CHECK_MSG(same, name + ": the float32 coordinates, widened exactly");
    RF_CHECK_MSG(r.soup.polygons.size() == 3 && r.soup.polygons[0] == poly({0, 1, 2}) && r.soup.polygons[2] == poly({1, 3, 2, 0}),
                 name + ": faces as stored");
  }
  // 4OFF: homogeneous coordinates divided by w
  {
    std::string s = "4OFF BINARY\n";
    put_be<std::int32_t>(s, 1); put_be<std::int32_t>(s, 0); put_be<std::int32_t>(s, 0);
    for(float x : {2.0f, 4.0f, -6.0f, 2.0f}) put_be<float>(s, x);
    const Read_result r = read_both("binary_4off.off", s);
    RF_CHECK_MSG(r.status == Status::OK && r.soup.points.size() == 1 && point_is(r.soup.points[0], 1, 2, -3), r.detail);
  }
  // nOFF: the dimension first; only 3
  {
    const Read_result r3 = read_both("binary_noff3.off", binary_off("nOFF BINARY", pts, faces, 0, 0, 3));
    RF_CHECK_MSG(r3.status == Status::OK && r3.soup.polygons.size() == 3, r3.detail);
    const Read_result r4 = read_both("binary_noff4.off", binary_off("nOFF BINARY", pts, faces, 0, 0, 4));
    RF_CHECK_MSG(r4.status == Status::FILE_PARSE_ERROR && r4.detail.find("dimension") != std::string::npos, r4.detail);
  }
  // a negative index is kept as an index no soup has (the input checks report it)
  {
    const Read_result r = read_both("binary_negative.off", binary_off("OFF BINARY", pts, {{0, -1, 2}}, 0, 0));
    RF_CHECK_MSG(r.status == Status::OK && r.soup.polygons.size() == 1 && r.soup.polygons[0][1] == BAD, r.detail);
  }
  // truncated anywhere, or data after the last face: FILE_PARSE_ERROR with the byte offset
  {
    const std::string whole = binary_off("COFF BINARY", pts, faces, 4, 3);
    for(std::size_t cut : {std::size_t(12), std::size_t(20), std::size_t(40), whole.size() - 1, whole.size() - 4}) {
      const Read_result r = read_both("binary_cut" + std::to_string(cut) + ".off", whole.substr(0, cut));
      RF_CHECK_MSG(r.status == Status::FILE_PARSE_ERROR && !r.detail.empty(), "cut at " + std::to_string(cut) + ": " + r.detail);
    }
    const Read_result r = read_both("binary_trailing.off", whole + std::string(4, '\0'));
    RF_CHECK_MSG(r.status == Status::FILE_PARSE_ERROR && r.detail.find("after the last face") != std::string::npos, r.detail);
    std::string negative = "OFF BINARY\n";
    put_be<std::int32_t>(negative, -1); put_be<std::int32_t>(negative, 0); put_be<std::int32_t>(negative, 0);
    const Read_result n = read_both("binary_negcount.off", negative);
    RF_CHECK_MSG(n.status == Status::FILE_PARSE_ERROR, n.detail);
  }
}

static std::string ply_header(const std::string& format, const std::string& vertex_props, std::size_t nv,
                              const std::string& face_props, std::size_t nf, const std::string& extra = "")
{
  return "ply\nformat " + format + " 1.0\ncomment made by test_io\nobj_info nothing\nelement vertex " +
         std::to_string(nv) + "\n" + vertex_props + "element face " + std::to_string(nf) + "\n" + face_props +
         extra + "end_header\n";
}

static void test_ply()
{
  // ASCII, with extra properties and an extra element, a quad, negative and out-of-range indices
  const std::string props = "property float x\nproperty float y\nproperty float z\nproperty uchar red\n";
  Read_result r = read_both("ascii.ply",
    ply_header("ascii", props, 4, "property list uchar int vertex_indices\nproperty int flags\n", 3,
               "element edge 1\nproperty int vertex1\nproperty int vertex2\n") +
    "0 0 0 255\n1 0 0 255\n0 1 nan 0\n1 1 0 1\n3 0 1 2 7\n4 0 1 3 2 0\n3 0 -1 9 0\n0 1\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 4 && r.soup.polygons.size() == 3);
  if(r.soup.points.size() == 4 && r.soup.polygons.size() == 3)
  {
    RF_CHECK(point_is(r.soup.points[1], 1, 0, 0) && std::isnan(r.soup.points[2][2]));
    RF_CHECK(r.soup.polygons[0] == poly({0, 1, 2}));
    RF_CHECK(r.soup.polygons[1] == poly({0, 1, 3, 2}));
    RF_CHECK(r.soup.polygons[2] == poly({0, BAD, 9}));
  }

  // binary little and big endian, double coordinates, ushort indices, vertex_index name, properties
  // before x, y, z
  for(int big = 0; big < 2; ++big)
  {
    std::string s = ply_header(big ? "binary_big_endian" : "binary_little_endian",
                               "property uchar flag\nproperty double x\nproperty double y\nproperty double z\nproperty float nx\n", 4,
                               "property list uchar ushort vertex_index\nproperty list int float texcoord\n", 2);
    const double pts[4][3] = {{0.1, 0.2, 0.3}, {1, 0, 0}, {0, 1, std::numeric_limits<double>::quiet_NaN()}, {1, 1, 1e300}};
    for(const auto& p : pts)
    {
      s += char(7);
      for(double x : p) { if(big) put_be(s, x); else put_le(s, x); }
      if(big) put_be(s, 0.5f); else put_le(s, 0.5f);
    }
    const std::uint16_t faces[2][4] = {{0, 1, 2, 0}, {1, 3, 2, 0}};
    for(int f = 0; f < 2; ++f)
    {
      const int n = (f == 0) ? 3 : 4;
      s += char(n);
      for(int k = 0; k < n; ++k) { if(big) put_be(s, faces[f][k]); else put_le(s, faces[f][k]); }
      if(big) put_be(s, std::int32_t(2)); else put_le(s, std::int32_t(2));
      for(int k = 0; k < 2; ++k) { if(big) put_be(s, 0.25f); else put_le(s, 0.25f); }
    }
    const std::string name = big ? "binary_be.ply" : "binary_le.ply";
    r = read_both(name, s);
    RF_CHECK_MSG(r.status == Status::OK, name + ": " + r.detail);
    RF_CHECK_MSG(r.soup.points.size() == 4 && r.soup.polygons.size() == 2, name);
    if(r.soup.points.size() == 4 && r.soup.polygons.size() == 2)
    {
      RF_CHECK(point_is(r.soup.points[0], 0.1, 0.2, 0.3) && point_is(r.soup.points[3], 1, 1, 1e300));
      RF_CHECK(std::isnan(r.soup.points[2][2]));
      RF_CHECK(r.soup.polygons[0] == poly({0, 1, 2}) && r.soup.polygons[1] == poly({1, 3, 2, 0}));
    }
    // truncated binary file
    r = read_both("trunc_" + name, s.substr(0, s.size() - 5));
    RF_CHECK_MSG(r.status == Status::FILE_PARSE_ERROR, "truncated " + name);
    RF_CHECK(!r.detail.empty());
  }

  // binary with int32 negative index
  {
    std::string s = ply_header("binary_little_endian", "property float x\nproperty float y\nproperty float z\n", 3,
                               "property list uchar int vertex_indices\n", 1);
    for(int i = 0; i < 9; ++i) put_le(s, float(i));
    s += char(3);
    put_le(s, std::int32_t(0)); put_le(s, std::int32_t(-5)); put_le(s, std::int32_t(2));
    r = read_both("negindex.ply", s);
    RF_CHECK_MSG(r.status == Status::OK, r.detail);
    RF_CHECK(r.soup.polygons.size() == 1 && r.soup.polygons[0] == poly({0, BAD, 2}));
    RF_CHECK(r.soup.points.size() == 3 && point_is(r.soup.points[2], 6, 7, 8));
  }

  // a point cloud (no face element)
  r = read_both("cloud.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 1 1\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 2 && r.soup.polygons.empty());

  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string vi = "property list uchar int vertex_indices\n";
  const std::string bad[] = {
    ply_header("ascii", xyz, 3, vi, 2) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",        // truncated
    ply_header("ascii", xyz, 3, vi, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", // trailing data
    ply_header("ascii", xyz, 3, vi, 1) + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",        // garbage
    ply_header("ascii", xyz, 3, vi, 1) + "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n",      // uchar count out of range
    ply_header("ascii", "property float x\nproperty float y\n", 1, vi, 0) + "0 0\n", // no z
    ply_header("ascii", xyz, 1, "property int flags\n", 1) + "0 0 0\n1\n",        // no vertex_indices
    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n",               // no end_header
    "ply\nelement vertex 0\nend_header\n",                                        // no format
    "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",     // unknown type
    "ply\nformat utf8 1.0\nend_header\n",                                         // unknown format
    "plx\nformat ascii 1.0\nend_header\n",                                        // signature
  };
  int k = 0;
  for(const std::string& text : bad)
  {
    const std::string name = "bad" + std::to_string(k++) + ".ply";
    r = read_both(name, text);
    RF_CHECK_MSG(r.status == Status::FILE_PARSE_ERROR, name);
    RF_CHECK_MSG(!r.detail.empty(), name);
  }
}

static std::string binary_stl(const std::string& header80, const std::vector<std::array<float, 9> >& tris)
{
  std::string s = header80;
  s.resize(80, ' ');
  put_le(s, std::uint32_t(tris.size()));
  for(const auto& t : tris)
  {
    for(int k = 0; k < 3; ++k) put_le(s, 0.0f); // normal
    for(float x : t) put_le(s, x);
    put_le(s, std::uint16_t(0));
  }
  return s;
}

static void test_stl()
{
  const std::string ascii =
    "solid test\n"
    "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n    endloop\n  endfacet\n"
    "  facet normal 0 0 1\n    outer loop\n      vertex 1 0 0\n      vertex 1 1 0\n      vertex 0 1 0\n    endloop\n  endfacet\n"
    "endsolid test\n";
  Read_result r = read_both("ascii.stl", ascii);
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 4 && r.soup.polygons.size() == 2);
  RF_CHECK(r.soup.polygons.size() == 2 && r.soup.polygons[0] == poly({0, 1, 2}) && r.soup.polygons[1] == poly({1, 3, 2}));

  // upper case keywords, two solids, NaN (never merged), -0 merged with 0
  r = read_both("ascii2.stl",
    "SOLID a\nFACET NORMAL 0 0 0\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX nan 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID a\n"
    "solid b\nfacet normal 0 0 0\nouter loop\nvertex -0 0 0\nvertex nan 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 4 && r.soup.polygons.size() == 2);
  RF_CHECK(r.soup.polygons.size() == 2 && r.soup.polygons[1] == poly({0, 3, 2}));

  const std::vector<std::array<float, 9> > tris = {
    {{0, 0, 0, 1, 0, 0, 0, 1, 0}}, {{1, 0, 0, 1, 1, 0, 0, 1, 0}}, {{0.1f, 0.2f, 0.3f, 1, 0, 0, 0, 1, 0}}};
  r = read_both("binary.stl", binary_stl("binary header", tris));
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 5 && r.soup.polygons.size() == 3);
  RF_CHECK(r.soup.polygons.size() == 3 && r.soup.polygons[1] == poly({1, 3, 2}) && r.soup.polygons[2] == poly({4, 1, 2}));
  RF_CHECK(r.soup.points.size() == 5 && point_is(r.soup.points[4], double(0.1f), double(0.2f), double(0.3f)));

  // a binary file whose header starts with "solid" (common in practice)
  r = read_both("binary_solid.stl", binary_stl("solid exported by some CAD program", tris));
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == 5 && r.soup.polygons.size() == 3);

  r = read_both("empty.stl", "");
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.empty() && r.soup.polygons.empty());

  const std::string full = binary_stl("binary header", tris);
  const std::string bad[] = {
    ascii.substr(0, ascii.size() - 40),                         // truncated in a facet
    ascii.substr(0, ascii.find("endsolid")),                    // missing endsolid
    "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n",
    "solid x\nfacet normal 0 0 1\nouter loop\nendloop\nendfacet\nendsolid x\n", // no vertices
    full.substr(0, full.size() - 10),                           // truncated binary
    "not an stl file",                                          // neither
  };
  int k = 0;
  for(const std::string& text : bad)
  {
    const std::string name = "bad" + std::to_string(k++) + ".stl";
    r = read_both(name, text);
    RF_CHECK_MSG(r.status == Status::FILE_PARSE_ERROR, name);
    RF_CHECK_MSG(!r.detail.empty(), name);
  }
}

static void test_files()
{
  // unreadable, unsupported, case-insensitive extensions, corrupt gzip, unchanged soup on failure
  RF::Polygon_soup soup;
  soup.points.push_back({{1, 2, 3}});
  std::string detail;
  RF_CHECK(RIO::read_polygon_soup(tmp("does_not_exist.off"), soup, &detail) == Status::FILE_NOT_READABLE);
  RF_CHECK(!detail.empty());
  RF_CHECK(RIO::read_polygon_soup(tmp("does_not_exist.off.gz"), soup, &detail) == Status::FILE_NOT_READABLE);
  RF_CHECK(RIO::read_polygon_soup(tmp_dir.string(), soup, &detail) == Status::UNSUPPORTED_FILE_FORMAT);
  write_file(tmp("dir.off"), "");
  fs::remove(tmp("dir.off"));
  fs::create_directory(tmp("dir.off"));
  RF_CHECK(RIO::read_polygon_soup(tmp("dir.off"), soup, &detail) == Status::FILE_NOT_READABLE);
  write_file(tmp("mesh.xyz"), "OFF\n0 0 0\n");
  RF_CHECK(RIO::read_polygon_soup(tmp("mesh.xyz"), soup, &detail) == Status::UNSUPPORTED_FILE_FORMAT);
  RF_CHECK(detail.find(".xyz") != std::string::npos);
  write_gz(tmp("mesh.gz"), "OFF\n0 0 0\n");
  RF_CHECK(RIO::read_polygon_soup(tmp("mesh.gz"), soup, &detail) == Status::UNSUPPORTED_FILE_FORMAT);
  RF_CHECK(RIO::read_polygon_soup(tmp("noextension"), soup, &detail) == Status::UNSUPPORTED_FILE_FORMAT);
  write_file(tmp("files_parse_error.off"), "OFF\n3 1 0\n0 0 0\n"); // ends early (the section writes its own file)
  RF_CHECK(RIO::read_polygon_soup(tmp("files_parse_error.off"), soup, nullptr) == Status::FILE_PARSE_ERROR); // null detail
  RF_CHECK(soup.points.size() == 1 && soup.polygons.empty()); // unchanged by the failures

  const std::string tri = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  write_file(tmp("UPPER.OFF"), tri);
  write_gz(tmp("UPPER.Off.GZ"), tri);
  RF_CHECK(RIO::read_polygon_soup(tmp("UPPER.OFF"), soup, &detail) == Status::OK && soup.polygons.size() == 1);
  RF_CHECK(RIO::read_polygon_soup(tmp("UPPER.Off.GZ"), soup, &detail) == Status::OK && soup.polygons.size() == 1);
  RF_CHECK(detail.empty());

  // a plain file named .gz is read (zlib reads uncompressed data transparently)
  write_file(tmp("plain.off.gz"), tri);
  RF_CHECK(RIO::read_polygon_soup(tmp("plain.off.gz"), soup, &detail) == Status::OK && soup.polygons.size() == 1);

  // truncated and corrupt gzip streams
  std::string big = "OFF\n1000 0 0\n";
  for(int i = 0; i < 1000; ++i) big += std::to_string(i) + " " + std::to_string(i * 0.37) + " 1.5\n";
  write_gz(tmp("full.off.gz"), big);
  const std::string gz = read_text(tmp("full.off.gz"));
  RF_CHECK(RIO::read_polygon_soup(tmp("full.off.gz"), soup, &detail) == Status::OK && soup.points.size() == 1000);
  write_file(tmp("truncated.off.gz"), gz.substr(0, gz.size() / 2));
  soup = RF::Polygon_soup();
  RF_CHECK_MSG(RIO::read_polygon_soup(tmp("truncated.off.gz"), soup, &detail) == Status::FILE_PARSE_ERROR, detail);
  RF_CHECK(!detail.empty() && soup.points.empty());
  std::string corrupt = gz;
  for(std::size_t i = 20; i < corrupt.size() && i < 60; ++i) corrupt[i] = static_cast<char>(corrupt[i] ^ 0x5A);
  write_file(tmp("corrupt.off.gz"), corrupt);
  RF_CHECK_MSG(RIO::read_polygon_soup(tmp("corrupt.off.gz"), soup, &detail) == Status::FILE_PARSE_ERROR, detail);
}

// ---------------------------------------------------------------------------------------------
// corpus

static std::vector<std::string> split_row(const std::string& line)
{
  std::vector<std::string> cells;
  std::string cell;
  for(std::size_t i = 1; i < line.size(); ++i)
  {
    if(line[i] == '|') { cells.push_back(cell); cell.clear(); }
    else cell += line[i];
  }
  for(std::string& c : cells)
  {
    const std::size_t b = c.find_first_not_of(' ');
    const std::size_t e = c.find_last_not_of(' ');
    c = (b == std::string::npos) ? std::string() : c.substr(b, e - b + 1);
  }
  return cells;
}

static void test_corpus()
{
  const fs::path dir = ricci_flow_test::shared_meshes();
  std::ifstream index((dir / "INDEX.md").string());
  RF_CHECK_MSG(index.good(), "INDEX.md in " + dir.string());
  std::string line;
  std::size_t col_file = 0, col_v = 0, col_f = 0, ncols = 0;
  bool header = false;
  int files = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while(std::getline(index, line))
  {
    if(line.empty() || line[0] != '|')
      continue;
    std::vector<std::string> cells = split_row(line);
    if(!header)
    {
      for(std::size_t i = 0; i < cells.size(); ++i)
      {
        if(cells[i] == "file") col_file = i;
        else if(cells[i] == "V") col_v = i;
        else if(cells[i] == "F") col_f = i;
      }
      ncols = cells.size();
      header = true;
      continue;
    }
    if(cells.size() != ncols || cells[col_file].find_first_not_of("-") == std::string::npos)
      continue; // separator row
    const std::string file = cells[col_file];
    const std::string path = (dir / file).string();
    Read_result r = read(path);
    ++files;
    if(cells[col_v] == "-")
    {
      RF_CHECK_MSG(r.status == Status::FILE_PARSE_ERROR, file + ": " + RF::status_name(r.status));
      continue;
    }
    RF_CHECK_MSG(r.status == Status::OK, file + ": " + RF::status_name(r.status) + " " + r.detail);
    const std::size_t v = std::stoul(cells[col_v]);
    const std::size_t f = std::stoul(cells[col_f]);
    RF_CHECK_MSG(r.soup.points.size() == v, file + ": V " + std::to_string(r.soup.points.size()) + " != " + cells[col_v]);
    RF_CHECK_MSG(r.soup.polygons.size() == f, file + ": F " + std::to_string(r.soup.polygons.size()) + " != " + cells[col_f]);
  }
  // every mesh file on disk is a row of INDEX.md (counted here from the directory tree, not from
  // the index): .off, .obj, .ply, .stl, plain or gzipped
  std::size_t on_disk = 0;
  for(const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if(!e.is_regular_file()) continue;
    std::string name = e.path().filename().string();
    if(name.size() > 3 && name.compare(name.size() - 3, 3, ".gz") == 0) name.resize(name.size() - 3);
    const std::string ext = name.size() > 4 ? name.substr(name.size() - 4) : std::string();
    if(ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl") ++on_disk;
  }
  RF_CHECK_MSG(files > 0 && std::size_t(files) == on_disk,
               "INDEX.md rows " + std::to_string(files) + ", mesh files on disk " + std::to_string(on_disk));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "corpus: " << files << " files read in " << seconds << " s from " << dir.string() << std::endl;

  // the three robustness cases, explicitly
  Read_result r = read((dir / "robustness/synthetic_truncated.off").string());
  RF_CHECK_MSG(r.status == Status::FILE_PARSE_ERROR, RF::status_name(r.status));
  RF_CHECK(!r.detail.empty());

  r = read((dir / "robustness/synthetic_bad_index.off").string());
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  bool out_of_range = false;
  for(const auto& p : r.soup.polygons)
    for(std::size_t i : p)
      if(i >= r.soup.points.size()) out_of_range = true;
  RF_CHECK(out_of_range);
  RF_CHECK(r.soup.polygons.size() == 4 && r.soup.polygons[3] == poly({1, 2, 7}));

  r = read((dir / "robustness/synthetic_nan_coord.off").string());
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  bool non_finite = false;
  for(const auto& p : r.soup.points)
    for(double x : p)
      if(!std::isfinite(x)) non_finite = true;
  RF_CHECK(non_finite);

  r = read((dir / "robustness/synthetic_empty.off").string());
  RF_CHECK(r.status == Status::OK && r.soup.points.empty() && r.soup.polygons.empty());
}

// ---------------------------------------------------------------------------------------------
// OBJ writer

static void test_obj_writer()
{
  const double third = 1.0 / 3.0;
  const std::vector<std::array<double, 3> > points = {
    {{0.1, third, -0.0}}, {{1e-300, 4.9406564584124654e-324, 1.7976931348623157e308}},
    {{-2.5, 123456789.123456789, 2.0 / 3.0}}, {{std::numeric_limits<double>::quiet_NaN(), 1, std::numeric_limits<double>::infinity()}}};
  const std::vector<std::array<std::size_t, 3> > triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
  const std::vector<std::array<double, 2> > uvs = {{{0.1, 0.7}}, {{third, 1e-17}}, {{-0.0, 1}}, {{0.5, -std::numeric_limits<double>::infinity()}}, {{0.25, 0.75}}};
  const std::vector<std::array<std::size_t, 3> > tri_uv = {{{4, 1, 0}}, {{2, 3, 1}}};

  const std::string path = tmp("written.obj");
  RF_CHECK(RIO::write_textured_obj(path, points, triangles, uvs, tri_uv, "Ricci flow test\nsecond line") == Status::OK);
  const std::string text = read_text(path);
  RF_CHECK(text.compare(0, 34, "# Ricci flow test\n# second line\nv ") == 0);
  RF_CHECK(text.find("nan") == std::string::npos && text.find("inf") == std::string::npos);
  RF_CHECK(text.find("f 1/5 2/2 3/1\nf 1/3 3/4 4/2\n") != std::string::npos);

  Read_result r = read(path);
  RF_CHECK_MSG(r.status == Status::OK, r.detail);
  RF_CHECK(r.soup.points.size() == points.size() && r.soup.polygons.size() == 2);
  if(r.soup.points.size() == points.size() && r.soup.polygons.size() == 2)
  {
    bool exact = true;
    for(std::size_t i = 0; i < 3; ++i)
      for(int k = 0; k < 3; ++k)
        if(std::memcmp(&r.soup.points[i][k], &points[i][k], sizeof(double)) != 0) exact = false;
    RF_CHECK(exact); // bitwise, including -0 and the subnormal
    RF_CHECK(point_is(r.soup.points[3], 0, 1, 0)); // non-finite written as 0
    RF_CHECK(r.soup.polygons[0] == poly({0, 1, 2}) && r.soup.polygons[1] == poly({0, 2, 3}));
  }
  // texture coordinates read back exactly
  {
    std::istringstream in(text);
    std::string l;
    std::vector<std::array<double, 2> > vt;
    while(std::getline(in, l))
      if(l.compare(0, 3, "vt ") == 0)
      {
        char* end = nullptr;
        const double u = std::strtod(l.c_str() + 3, &end);
        const double v = std::strtod(end, nullptr);
        vt.push_back({{u, v}});
      }
    RF_CHECK(vt.size() == uvs.size());
    if(vt.size() == uvs.size())
    {
      RF_CHECK(vt[0][0] == 0.1 && vt[0][1] == 0.7 && vt[1][0] == third && vt[1][1] == 1e-17);
      RF_CHECK(vt[2][0] == 0 && std::signbit(vt[2][0]) && vt[3][1] == 0 && vt[4][1] == 0.75);
    }
  }

  // per-vertex uvs
  const std::vector<std::array<double, 2> > vuv = {{{0, 0}}, {{1, 0}}, {{0, 1}}, {{1, 1}}};
  RF_CHECK(RIO::write_textured_obj(tmp("vertex_uv.obj"), points, triangles, vuv) == Status::OK);
  const std::string t2 = read_text(tmp("vertex_uv.obj"));
  RF_CHECK(t2.compare(0, 2, "v ") == 0); // no comment
  RF_CHECK(t2.find("vt 1 1\n") != std::string::npos);
  RF_CHECK(t2.find("f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n") != std::string::npos);
  r = read(tmp("vertex_uv.obj"));
  RF_CHECK(r.status == Status::OK && r.soup.polygons.size() == 2 && r.soup.polygons[1] == poly({0, 2, 3}));
  RF_CHECK(RIO::write_textured_obj(tmp("vertex_uv2.obj"), points, triangles, vuv, "comment") == Status::OK);
  RF_CHECK(read_text(tmp("vertex_uv2.obj")).compare(0, 12, "# comment\nv ") == 0);

  // untextured faces
  const std::vector<std::array<double, 2> > no_uvs;
  const std::vector<std::array<std::size_t, 3> > no_uv_indices;
  RF_CHECK(RIO::write_textured_obj(tmp("plain.obj"), points, triangles, no_uvs, no_uv_indices) == Status::OK);
  RF_CHECK(read_text(tmp("plain.obj")).find("f 1 2 3\nf 1 3 4\n") != std::string::npos);

  // not writable
  RF_CHECK(RIO::write_textured_obj(tmp("no_such_dir/x.obj"), points, triangles, vuv) == Status::FILE_NOT_WRITABLE);
  RF_CHECK(RIO::write_textured_obj(tmp_dir.string(), points, triangles, vuv) == Status::FILE_NOT_WRITABLE);
}


int main(int argc, char** argv)
{
  tmp_dir = fs::temp_directory_path() /
            ("ricci_flow_test_io_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(tmp_dir);

  using ricci_flow_test::Needs;
  const int code = ricci_flow_test::run_sections(argc, argv, {
    { "off", test_off, Needs::NOTHING },
    { "obj", test_obj, Needs::NOTHING },
    { "ply", test_ply, Needs::NOTHING },
    { "stl", test_stl, Needs::NOTHING },
    { "files", test_files, Needs::NOTHING },
    { "obj writer", test_obj_writer, Needs::NOTHING },
    { "binary off", test_binary_off, Needs::NOTHING },
    { "corpus", test_corpus, Needs::CORPUS },
  });

  std::error_code ec;
  fs::remove_all(tmp_dir, ec);
  return code;
}
