// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// visual_outputs.h: the pictures the commands write beside their meshes: the checkerboard and
// IBFV textures with their MTL file, SVG drawings of layouts, glTF animations of frames. One
// translation unit (visual_outputs.cpp) holds the writers, so that the commands do not compile
// libpng's and the visualization headers again. Part of the program, not of the library.

#ifndef RICCI_FLOW_PROGRAM_VISUAL_OUTPUTS_H
#define RICCI_FLOW_PROGRAM_VISUAL_OUTPUTS_H

#include "program.h"

#include <CGAL/Ricci_flow/Image.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/IO/write_textured_obj.h>

#include <array>
#include <string>
#include <vector>

namespace ricci_flow_cli {

typedef std::vector<std::array<double, 2> > Uv_list;
typedef std::vector<std::array<double, 3> > Point_list;
typedef std::vector<std::array<std::size_t, 3> > Triangle_list;

/// a texture beside an OBJ file: OUT.obj gets `mtllib <stem>.mtl` and `usemtl <kind>`, the MTL
/// file names the PNG `<stem>_<kind>.png`
struct Texture_files
{
  std::string kind;          // "checker" or "ibfv"
  std::string material_path; // <OUT stem>.mtl
  std::string image_path;    // <OUT stem>_<kind>.png
  RF::IO::Obj_material material; // as the OBJ names them (file names, relative)
};

/// the texture files of `kind` beside `obj_path`
Texture_files texture_files_for(const std::string& obj_path, const std::string& kind);

/// texture coordinates in the unit square from a layout (a similarity: conformal stays
/// conformal); `scale` and `offset` receive it (uv = scale * layout + offset)
Uv_list unit_square_uv(const Uv_list& layout, double* scale = nullptr, std::array<double, 2>* offset = nullptr);

/// the checkerboard image of the textures (512 x 512, 16 x 16 squares)
RF::Image checker_image();

/// the IBFV texture of the curvature flow of the conformal factors `u` (one per vertex of `tri`)
/// over the texture triangles `corner_uv` (unit square, one per corner of `tri`): streaks along
/// grad u (where curvature flows), coloured by -u (red where it comes from, blue where it goes)
RF::Image curvature_flow_image(const RF::Intrinsic_triangulation& tri, const Uv_list& corner_uv, const std::vector<double>& u,
                               std::size_t resolution = 512);

/// writes the PNG and the MTL of `files` atomically; OK or the status, with `error` naming the file
RF::Status write_texture(const Texture_files& files, const RF::Image& image, const std::string& header, std::string& error);

/// writes the SVG of the planar layout `corner_uv` (one point per corner of `tri`), with the
/// unit circle when `unit_circle`; atomically
RF::Status write_layout_svg_file(const std::string& path, const RF::Intrinsic_triangulation& tri, const Uv_list& corner_uv,
                                 bool unit_circle, const std::string& title);

/// one mesh and its animation frames for `write_animation_glb()`
struct Animation
{
  std::string name;
  Point_list positions;               // frame 0
  Triangle_list triangles;
  Uv_list uvs;                        // per vertex, unit square; empty: none
  std::vector<Point_list> frame_positions;              // per frame (frame 0 included); empty: static shape
  std::vector<std::vector<RF::Rgb8> > frame_colors;     // per frame; empty: no colours
  double seconds_per_frame = 0.5;
  RF::Image texture;                  // empty: none
};

/// writes `a` as a .glb (morph targets and a weights animation); atomically
RF::Status write_animation_glb(const std::string& path, const Animation& a);

} // namespace ricci_flow_cli

#endif // RICCI_FLOW_PROGRAM_VISUAL_OUTPUTS_H
