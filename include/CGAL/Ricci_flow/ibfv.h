// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IBFV_H
#define CGAL_RICCI_FLOW_IBFV_H

/// \file ibfv.h
/// Image-based flow visualization (van Wijk 2002) of a vector field in the texture domain of a
/// layout (the paper's figures 5 and 9d: the curvature flow, computed in the plane and mapped
/// back onto the surface as a texture).

#include <CGAL/Ricci_flow/Image.h>
#include <CGAL/Ricci_flow/Intrinsic_triangulation.h>
#include <CGAL/Ricci_flow/visual_quantities.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
The parameters of `ibfv_texture()`: the paper's 512^2 texture, 64^2 noise and a blend of about 0.1.
*/
struct Ibfv_settings
{
  std::size_t resolution = 512;       ///< the texture is resolution x resolution pixels
  std::size_t noise_resolution = 64;  ///< the noise is noise_resolution^2 cells, each stretched over resolution / noise_resolution pixels
  double blend = 0.1;                 ///< alpha: every iteration keeps 1 - alpha of the advected texture and adds alpha of the noise
  std::size_t iterations = 150;       ///< advection steps (the result is what the animation shows after that many frames)
  double step = 3;                    ///< advection distance per step in pixels where the field is strong (about 3 cells of noise over the 1/alpha steps a streak remembers)
  std::size_t noise_period = 32;      ///< steps after which every noise cell repeats its value (its phase is random)
  std::uint64_t seed = 1;             ///< the noise's seed (the result is the same on every platform)
  Rgb8 background = Rgb8{{255, 255, 255}}; ///< the colour outside the layout
};

/*!
\ingroup PkgRicciFlowRef
Which face of a layout covers each pixel of a texture, and where in it (see `Image` for the
pixels' texture coordinates).
*/
struct Texture_raster
{
  std::size_t width = 0, height = 0;
  /// per pixel, the face whose texture triangle holds the pixel's centre, or `Intrinsic_triangulation::null()`
  std::vector<Intrinsic_triangulation::Index> face;
  /// per pixel, its barycentric coordinates in that face (weights of corners 3f, 3f+1, 3f+2)
  std::vector<std::array<double, 3> > barycentric;
};

/*!
\ingroup PkgRicciFlowRef
rasterizes the texture triangles `corner_uv` (one point per corner of `tri`, in the unit square,
for example from `checkerboard_uv()`) into a `width` x `height` raster. Where triangles overlap
(a layout that is not injective) the face of larger index wins.
*/
inline Texture_raster rasterize_texture(const Intrinsic_triangulation& tri, const std::vector<std::array<double, 2> >& corner_uv,
                                        std::size_t width, std::size_t height)
{
  typedef Intrinsic_triangulation::Index Index;
  Texture_raster r;
  r.width = width; r.height = height;
  r.face.assign(width * height, Intrinsic_triangulation::null());
  r.barycentric.assign(width * height, std::array<double, 3>{{0.0, 0.0, 0.0}});
  for(Index f = 0; f < Index(tri.number_of_faces()); ++f) {
    double px[3], py[3]; // in pixel units, y down
    for(int k = 0; k < 3; ++k) {
      px[k] = corner_uv[3 * f + Index(k)][0] * double(width);
      py[k] = (1 - corner_uv[3 * f + Index(k)][1]) * double(height);
    }
    const double det = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
    if(!(std::abs(det) > 0) || !std::isfinite(det)) continue;
    const double x0 = (std::max)(0.0, std::floor((std::min)({px[0], px[1], px[2]}) - 0.5));
    const double x1 = (std::min)(double(width) - 1, std::ceil((std::max)({px[0], px[1], px[2]})));
    const double y0 = (std::max)(0.0, std::floor((std::min)({py[0], py[1], py[2]}) - 0.5));
    const double y1 = (std::min)(double(height) - 1, std::ceil((std::max)({py[0], py[1], py[2]})));
    for(double y = y0; y <= y1; ++y)
      for(double x = x0; x <= x1; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        const double b1 = ((cx - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (cy - py[0])) / det;
        const double b2 = ((px[1] - px[0]) * (cy - py[0]) - (cx - px[0]) * (py[1] - py[0])) / det;
        const double b0 = 1 - b1 - b2;
        const double eps = -1e-9;
        if(b0 < eps || b1 < eps || b2 < eps) continue;
        const std::size_t i = std::size_t(y) * width + std::size_t(x);
        r.face[i] = f;
        r.barycentric[i] = std::array<double, 3>{{b0, b1, b2}};
      }
  }
  return r;
}

namespace internal {

/// splitmix64: a small deterministic generator (the standard distributions differ between libraries)
inline std::uint64_t splitmix64(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

} // namespace internal

/*!
\ingroup PkgRicciFlowRef
computes the image-based flow visualization of the field `face_field` (one vector per face of
`tri`, in texture units: for example `face_gradients()` of a potential in `corner_uv`) over the
texture triangles `corner_uv` (one point per corner, in the unit square). Following van Wijk,
every step advects the texture backwards along the field (bilinear sampling at p - v(p)) and
blends in a little noise: T_{n+1}(p) = (1 - alpha) T_n(p - v(p)) + alpha N_n(p), the noise
N_n a `noise_resolution`^2 grid of cells whose values switch between 0 and 1 with a period of
`noise_period` steps and a random phase per cell. After `iterations` steps the streaks run along
the field; their contrast is stretched to the full range (1% and 99% quantiles). The field is
used as a direction: its speed is `step` pixels where |v| is at least a tenth of its largest
value and falls linearly to zero below, so the flow's sources and sinks show as noise.

With `vertex_scalar` (one value per vertex) every pixel takes the colour of the interpolated
value in `diverging_color()` (scaled by the largest |value|), darkened by the streaks; otherwise
the streaks are grey. Pixels outside the layout get `settings.background`.
*/
inline Image ibfv_texture(const Intrinsic_triangulation& tri, const std::vector<std::array<double, 2> >& corner_uv,
                          const std::vector<std::array<double, 2> >& face_field, const std::vector<double>* vertex_scalar = nullptr,
                          const Ibfv_settings& settings = Ibfv_settings())
{
  typedef Intrinsic_triangulation::Index Index;
  const std::size_t W = (std::max)(std::size_t(1), settings.resolution), H = W, N = W * H;
  const Texture_raster raster = rasterize_texture(tri, corner_uv, W, H);
  // per-pixel velocity in pixels, y down
  double vmax = 0;
  for(const auto& v : face_field) if(std::isfinite(v[0]) && std::isfinite(v[1])) vmax = (std::max)(vmax, std::hypot(v[0], v[1]));
  std::vector<std::array<float, 2> > vel(N, std::array<float, 2>{{0.f, 0.f}});
  for(std::size_t i = 0; i < N; ++i) {
    const Index f = raster.face[i];
    if(f == Intrinsic_triangulation::null() || !(vmax > 0)) continue;
    const double vx = face_field[f][0] * double(W), vy = -face_field[f][1] * double(H);
    const double n = std::hypot(vx, vy), s = std::hypot(face_field[f][0], face_field[f][1]) / vmax;
    if(!(n > 0) || !std::isfinite(n)) continue;
    const double speed = settings.step * (std::min)(1.0, 10 * s);
    vel[i] = std::array<float, 2>{{float(speed * vx / n), float(speed * vy / n)}};
  }
  // noise phases
  const std::size_t G = (std::max)(std::size_t(1), settings.noise_resolution);
  std::vector<double> phase(G * G);
  std::uint64_t state = settings.seed;
  for(double& p : phase) p = double(internal::splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
  const double period = double((std::max)(std::size_t(1), settings.noise_period));
  auto noise = [&](std::size_t x, std::size_t y, std::size_t n) {
    const std::size_t gx = (std::min)(G - 1, x * G / W), gy = (std::min)(G - 1, y * G / H);
    const double t = double(n) / period + phase[gy * G + gx];
    return (t - std::floor(t)) < 0.5 ? 1.0f : 0.0f;
  };
  std::vector<float> T(N), next(N);
  for(std::size_t y = 0; y < H; ++y) for(std::size_t x = 0; x < W; ++x) T[y * W + x] = noise(x, y, 0);
  const float a = float(settings.blend);
  for(std::size_t n = 1; n <= settings.iterations; ++n) {
    for(std::size_t y = 0; y < H; ++y)
      for(std::size_t x = 0; x < W; ++x) {
        const std::size_t i = y * W + x;
        const float nz = noise(x, y, n);
        if(raster.face[i] == Intrinsic_triangulation::null()) { next[i] = nz; continue; }
        // bilinear sample of T at the pixel centre minus the velocity
        const double sx = (std::max)(0.0, (std::min)(double(W) - 1.001, double(x) - vel[i][0]));
        const double sy = (std::max)(0.0, (std::min)(double(H) - 1.001, double(y) - vel[i][1]));
        const std::size_t ix = std::size_t(sx), iy = std::size_t(sy);
        const float fx = float(sx - double(ix)), fy = float(sy - double(iy));
        const float t00 = T[iy * W + ix], t10 = T[iy * W + ix + 1], t01 = T[(iy + 1) * W + ix], t11 = T[(iy + 1) * W + ix + 1];
        const float s = (1 - fy) * ((1 - fx) * t00 + fx * t10) + fy * ((1 - fx) * t01 + fx * t11);
        next[i] = (1 - a) * s + a * nz;
      }
    T.swap(next);
  }
  // contrast stretch over the layout's pixels
  std::vector<float> inside;
  for(std::size_t i = 0; i < N; ++i) if(raster.face[i] != Intrinsic_triangulation::null()) inside.push_back(T[i]);
  float lo = 0, hi = 1;
  if(!inside.empty()) {
    std::sort(inside.begin(), inside.end());
    lo = inside[inside.size() / 100];
    hi = inside[inside.size() - 1 - inside.size() / 100];
  }
  double smax = 0;
  if(vertex_scalar) for(double s : *vertex_scalar) if(std::isfinite(s)) smax = (std::max)(smax, std::abs(s));
  Image im(W, H, settings.background);
  for(std::size_t y = 0; y < H; ++y)
    for(std::size_t x = 0; x < W; ++x) {
      const std::size_t i = y * W + x;
      const Index f = raster.face[i];
      if(f == Intrinsic_triangulation::null()) continue;
      const double I = hi > lo ? (std::max)(0.0, (std::min)(1.0, double(T[i] - lo) / double(hi - lo))) : 0.5;
      Rgb8 base{{235, 235, 235}};
      if(vertex_scalar) {
        double s = 0;
        for(int k = 0; k < 3; ++k) s += raster.barycentric[i][std::size_t(k)] * (*vertex_scalar)[tri.origin(3 * f + Index(k))];
        base = diverging_color(s, smax);
      }
      Rgb8 c;
      for(int k = 0; k < 3; ++k) c[std::size_t(k)] = static_cast<unsigned char>(std::lround(double(base[std::size_t(k)]) * (0.2 + 0.8 * I)));
      im.set(x, y, c);
    }
  return im;
}

/*!
\ingroup PkgRicciFlowRef
renders the texture `texture` through the texture triangles `corner_uv` of `tri` into an image
of the layout itself (for a picture of the texture domain): the same as `texture` inside the
layout's triangles and `background` elsewhere, with the layout's edges drawn in `edge_colour`
when `draw_edges` is set.
*/
inline Image layout_picture(const Intrinsic_triangulation& tri, const std::vector<std::array<double, 2> >& corner_uv,
                            const Image& texture, bool draw_edges = false, Rgb8 edge_colour = Rgb8{{90, 90, 90}},
                            Rgb8 background = Rgb8{{255, 255, 255}})
{
  Image im(texture.width, texture.height, background);
  const Texture_raster r = rasterize_texture(tri, corner_uv, texture.width, texture.height);
  for(std::size_t i = 0; i < r.face.size(); ++i)
    if(r.face[i] != Intrinsic_triangulation::null()) {
      const std::size_t x = i % texture.width, y = i / texture.width;
      const std::array<double, 3>& b = r.barycentric[i];
      const double m = (std::min)({b[0], b[1], b[2]});
      im.set(x, y, draw_edges && m < 0.04 ? edge_colour : texture.at(x, y));
    }
  return im;
}

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IBFV_H
