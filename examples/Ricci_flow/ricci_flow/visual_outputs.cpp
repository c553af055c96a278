// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers
//
// visual_outputs.cpp: the writers of visual_outputs.h.

#include "visual_outputs.h"

#include <CGAL/Ricci_flow/checkerboard.h>
#include <CGAL/Ricci_flow/ibfv.h>
#include <CGAL/Ricci_flow/visual_quantities.h>
#include <CGAL/Ricci_flow/IO/write_glb.h>
#include <CGAL/Ricci_flow/IO/write_png.h>
#include <CGAL/Ricci_flow/IO/write_svg.h>

#include <cstdio>

namespace ricci_flow_cli {

namespace {
std::string file_name_of(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
} // namespace

Texture_files texture_files_for(const std::string& obj_path, const std::string& kind)
{
  Texture_files t;
  t.kind = kind;
  const std::string stem = without_extension(obj_path);
  t.material_path = stem + ".mtl";
  t.image_path = stem + "_" + kind + ".png";
  t.material.library = file_name_of(t.material_path);
  t.material.name = kind;
  return t;
}

Uv_list unit_square_uv(const Uv_list& layout, double* scale, std::array<double, 2>* offset)
{
  RF::Uv_similarity s;
  const Uv_list t = RF::checkerboard_uv(layout, 0, 1, &s);
  if(scale) *scale = s.scale;
  if(offset) *offset = s.offset;
  return t;
}

RF::Image checker_image() { return RF::checkerboard_image(512, 16); }

RF::Image curvature_flow_image(const RF::Intrinsic_triangulation& tri, const Uv_list& corner_uv, const std::vector<double>& u,
                               std::size_t resolution)
{
  const std::vector<std::array<double, 2> > field = RF::face_gradients<2>(tri, corner_uv, u);
  double mean = 0;
  for(double x : u) mean += x / double(u.size());
  std::vector<double> colour(u.size());
  for(std::size_t v = 0; v < u.size(); ++v) colour[v] = mean - u[v];
  RF::Ibfv_settings s;
  s.resolution = resolution;
  s.noise_resolution = resolution / 8;
  return RF::ibfv_texture(tri, corner_uv, field, &colour, s);
}

RF::Status write_texture(const Texture_files& files, const RF::Image& image, const std::string& header, std::string& error)
{
  RF::Status s = write_atomically(files.image_path, [&](const std::string& p) { return RF::IO::write_png(p, image); });
  if(s != RF::Status::OK) { error = files.image_path; return s; }
  s = write_atomically(files.material_path, [&](const std::string& p) {
    return RF::IO::write_mtl(p, files.material.name, file_name_of(files.image_path), header);
  });
  if(s != RF::Status::OK) { std::remove(files.image_path.c_str()); error = files.material_path; }
  return s;
}

RF::Status write_layout_svg_file(const std::string& path, const RF::Intrinsic_triangulation& tri, const Uv_list& corner_uv,
                                 bool unit_circle, const std::string& title)
{
  RF::IO::Layout_svg_options o;
  o.unit_circle = unit_circle;
  o.title = title;
  if(tri.number_of_faces() > 20000) o.edge_color.clear(); // the boundary alone: a readable picture and file
  return write_atomically(path, [&](const std::string& p) { return RF::IO::write_layout_svg(p, tri, corner_uv, o); });
}

RF::Status write_animation_glb(const std::string& path, const Animation& a)
{
  RF::IO::Glb_mesh m;
  m.name = a.name;
  m.positions = a.positions;
  m.triangles = a.triangles;
  m.uvs = a.uvs;
  m.frame_positions = a.frame_positions;
  if(!a.frame_colors.empty()) m.colors = a.frame_colors.front();
  if(a.frame_colors.size() >= 2) m.frame_colors = a.frame_colors;
  if(m.frame_positions.size() == 1) m.frame_positions.clear();
  // a colour animation alone needs as many shape frames as colour frames, or none
  m.seconds_per_frame = a.seconds_per_frame;
  if(!a.texture.empty() && !RF::IO::encode_png(a.texture, m.texture_png)) return RF::Status::INVALID_PARAMETER;
  return write_atomically(path, [&](const std::string& p) { return RF::IO::write_glb(p, m); });
}

} // namespace ricci_flow_cli
