// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pictures the command-line program writes, in its tests (test_cli.cpp, test_cap_commands.cpp):
// - a PNG decodes (libpng, include/CGAL/Ricci_flow/IO/write_png.h) and is not blank: split into
//   8 x 8 tiles, more than half of the tiles hold at least two clearly different colours (so a
//   picture of one colour, or one colour with a few stray pixels, fails);
// - an MTL file names its texture image (`map_Kd`), an OBJ names its MTL file and material
//   (`mtllib`, `usemtl`), and the names resolve to files beside it;
// - an SVG file is well-formed XML with an <svg> root (python3's xml.etree; a visible skip where
//   python3 is absent);
// - .glb files pass the Khronos glTF validator (scripts/visualization/validate_gltf.js, node and the
//   npm gltf-validator of the repository's package.json; a visible skip where either is absent).

#ifndef RICCI_FLOW_TEST_VISUAL_CHECKS_H
#define RICCI_FLOW_TEST_VISUAL_CHECKS_H

#include "ricci_flow_test.h"

#include <CGAL/Ricci_flow/Image.h>
#include <CGAL/Ricci_flow/IO/write_png.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#ifndef RICCI_FLOW_SOURCE_DIR
#error "RICCI_FLOW_SOURCE_DIR must name the source tree (for scripts/visualization/validate_gltf.js)"
#endif
#ifndef RICCI_FLOW_PYTHON
#define RICCI_FLOW_PYTHON "python3"
#endif

namespace visual_checks {

/// runs a shell command; its exit code (-1 if it could not run or ended by a signal)
inline int shell(const std::string& command)
{
  const int s = std::system(command.c_str());
  if(s == -1 || !WIFEXITED(s)) return -1;
  return WEXITSTATUS(s);
}

/// `s` quoted for the shell
inline std::string quoted(const std::string& s)
{
  std::string q = "'";
  for(char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// the directory part of `path` with its slash ("" for a bare file name)
inline std::string directory_of(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

/// the two colours differ by more than `threshold` in some channel
inline bool different(const unsigned char* a, const unsigned char* b, int threshold = 24)
{
  for(int c = 0; c < 3; ++c)
    if(std::abs(int(a[c]) - int(b[c])) > threshold) return true;
  return false;
}

/// the fraction of the 8 x 8 tiles of `im` that hold two clearly different colours
inline double varied_tile_fraction(const CGAL::Ricci_flow::Image& im)
{
  if(im.width < 8 || im.height < 8) return 0;
  const std::size_t tiles = 8;
  std::size_t varied = 0;
  for(std::size_t ty = 0; ty < tiles; ++ty)
    for(std::size_t tx = 0; tx < tiles; ++tx) {
      const std::size_t x0 = tx * im.width / tiles, x1 = (tx + 1) * im.width / tiles;
      const std::size_t y0 = ty * im.height / tiles, y1 = (ty + 1) * im.height / tiles;
      const unsigned char* first = &im.pixels[3 * (y0 * im.width + x0)];
      bool found = false;
      for(std::size_t y = y0; y < y1 && !found; ++y)
        for(std::size_t x = x0; x < x1 && !found; ++x)
          found = different(first, &im.pixels[3 * (y * im.width + x)]);
      varied += found;
    }
  return double(varied) / double(tiles * tiles);
}

/// the number of distinct colours of `im`
inline std::size_t distinct_colours(const CGAL::Ricci_flow::Image& im)
{
  std::vector<bool> seen(std::size_t(1) << 24, false);
  std::size_t n = 0;
  for(std::size_t i = 0; i + 2 < im.pixels.size(); i += 3) {
    const std::size_t c = std::size_t(im.pixels[i]) << 16 | std::size_t(im.pixels[i + 1]) << 8 | std::size_t(im.pixels[i + 2]);
    if(!seen[c]) { seen[c] = true; ++n; }
  }
  return n;
}

/// checks that `path` is a PNG that decodes and is not blank (more than half of its tiles hold
/// two colours); the decoded image in `image`
inline bool check_png(const std::string& path, const std::string& context, CGAL::Ricci_flow::Image& image)
{
  image = CGAL::Ricci_flow::Image();
  const CGAL::Ricci_flow::Status s = CGAL::Ricci_flow::IO::read_png(path, image);
  RF_CHECK_MSG(s == CGAL::Ricci_flow::Status::OK && !image.empty(), context + ": " + path + " does not decode as a PNG");
  if(s != CGAL::Ricci_flow::Status::OK || image.empty()) return false;
  const double varied = varied_tile_fraction(image);
  RF_CHECK_MSG(varied > 0.5, context + ": " + path + " is blank: only " + std::to_string(varied) +
                             " of its tiles hold more than one colour");
  return varied > 0.5;
}

/// the first argument of the first line of the text file `path` that starts with `key`, or ""
inline std::string first_value(const std::string& path, const std::string& key)
{
  std::ifstream in(path.c_str());
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ls(line);
    std::string k, v;
    if((ls >> k) && k == key && (ls >> v)) return v;
  }
  return std::string();
}

/// checks that the OBJ `obj` names the MTL file `mtl` (mtllib, relative to the OBJ) and the
/// material `material` (usemtl), that the MTL defines it (newmtl) with a texture (map_Kd) that
/// exists beside it; returns the texture's path ("" on failure)
inline std::string check_obj_material(const std::string& obj, const std::string& mtl, const std::string& material,
                                      const std::string& context)
{
  const std::string lib = first_value(obj, "mtllib"), use = first_value(obj, "usemtl");
  RF_CHECK_MSG(!lib.empty() && directory_of(obj) + lib == mtl, context + ": " + obj + " names the MTL '" + lib + "', not " + mtl);
  RF_CHECK_MSG(use == material, context + ": " + obj + " uses the material '" + use + "', not " + material);
  if(lib.empty()) return std::string();
  const std::string mtl_path = directory_of(obj) + lib;
  RF_CHECK_MSG(first_value(mtl_path, "newmtl") == material, context + ": " + mtl_path + " does not define " + material);
  const std::string map = first_value(mtl_path, "map_Kd");
  RF_CHECK_MSG(!map.empty(), context + ": " + mtl_path + " names no texture (map_Kd)");
  if(map.empty()) return std::string();
  const std::string image = directory_of(mtl_path) + map;
  std::ifstream f(image.c_str());
  RF_CHECK_MSG(bool(f), context + ": the texture " + image + " named by " + mtl_path + " is missing");
  return f ? image : std::string();
}

/// checks that `path` is well-formed XML with an <svg> root and at least `elements` elements
inline void check_svg(const std::string& path, const std::string& context, std::size_t elements = 5)
{
  if(shell(std::string(RICCI_FLOW_PYTHON) + " -c 'import xml.etree.ElementTree' >/dev/null 2>&1") != 0) {
    ricci_flow_test::skip(context + ": the SVG is not parsed: python3 with xml.etree is absent");
    return;
  }
  const int code = shell(std::string(RICCI_FLOW_PYTHON) +
                         " -c 'import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); "
                         "sys.exit(0 if r.tag == \"{http://www.w3.org/2000/svg}svg\" and len(list(r.iter())) >= int(sys.argv[2]) else 3)' " +
                         quoted(path) + " " + std::to_string(elements));
  RF_CHECK_MSG(code == 0, context + ": " + path + (code == 3 ? " is not an SVG drawing" : " is not well-formed XML"));
}

/// checks that the .glb files pass the Khronos glTF validator with no error (a visible skip where
/// node or the npm gltf-validator is absent)
inline void check_glb(const std::vector<std::string>& files, const std::string& context)
{
  if(files.empty()) return;
  if(shell("node --version >/dev/null 2>&1") != 0) { ricci_flow_test::skip(context + ": glTF validation: node is absent"); return; }
  std::string cmd = "node " + quoted(std::string(RICCI_FLOW_SOURCE_DIR) + "/scripts/visualization/validate_gltf.js");
  for(const std::string& f : files) cmd += " " + quoted(f);
  const int code = shell(cmd);
  if(code == 77) { ricci_flow_test::skip(context + ": glTF validation: npm gltf-validator is not installed (npm ci)"); return; }
  RF_CHECK_MSG(code == 0, context + ": the Khronos glTF validator found errors (see above)");
}

} // namespace visual_checks

#endif // RICCI_FLOW_TEST_VISUAL_CHECKS_H
