// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IMAGE_H
#define CGAL_RICCI_FLOW_IMAGE_H

/// \file Image.h
/// An 8-bit RGB raster image in memory (the textures the visualization functions compute; the
/// PNG writer of IO/write_png.h writes it), and the colour type of the colour maps.

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Ricci_flow {

/*!
\ingroup PkgRicciFlowRef
An sRGB colour with 8 bits per channel: red, green, blue.
*/
typedef std::array<unsigned char, 3> Rgb8;

/*!
\ingroup PkgRicciFlowRef
An 8-bit RGB image, rows from the top of the picture to its bottom, pixels left to right.

As a texture of a triangle mesh, the pixel (x, y) covers the texture coordinates
u in [x/width, (x+1)/width] and v in [1 - (y+1)/height, 1 - y/height]: v = 0 is the bottom row, as
in Wavefront OBJ and in the texture coordinates of glTF after its flip (`IO::write_glb()` flips v).
*/
struct Image
{
  std::size_t width = 0;                ///< pixels per row
  std::size_t height = 0;               ///< rows
  std::vector<unsigned char> pixels;    ///< 3 bytes (R, G, B) per pixel, row after row

  Image() {}
  /// a `width` x `height` image filled with `fill`
  Image(std::size_t w, std::size_t h, const Rgb8& fill = Rgb8{{255, 255, 255}})
    : width(w), height(h), pixels(3 * w * h)
  {
    for(std::size_t i = 0; i < w * h; ++i)
      for(int c = 0; c < 3; ++c) pixels[3 * i + std::size_t(c)] = fill[std::size_t(c)];
  }
  /// the colour of pixel (x, y)
  Rgb8 at(std::size_t x, std::size_t y) const
  {
    const std::size_t i = 3 * (y * width + x);
    return Rgb8{{pixels[i], pixels[i + 1], pixels[i + 2]}};
  }
  /// sets pixel (x, y) to `c`
  void set(std::size_t x, std::size_t y, const Rgb8& c)
  {
    const std::size_t i = 3 * (y * width + x);
    pixels[i] = c[0]; pixels[i + 1] = c[1]; pixels[i + 2] = c[2];
  }
  /// true when the image has no pixel
  bool empty() const { return width == 0 || height == 0; }
};

} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IMAGE_H
