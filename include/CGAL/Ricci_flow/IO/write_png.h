// Copyright (c) 2026 Ricci_flow contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Ricci_flow developers

#ifndef CGAL_RICCI_FLOW_IO_WRITE_PNG_H
#define CGAL_RICCI_FLOW_IO_WRITE_PNG_H

/// \file write_png.h
/// PNG files of an `Image` through libpng (Debian: libpng-dev; link `PNG::PNG`): encoding to
/// memory (for the textures a glTF file embeds), writing and reading.

#include <CGAL/Ricci_flow/Image.h>
#include <CGAL/Ricci_flow/Status.h>

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <string>
#include <vector>

namespace CGAL {
namespace Ricci_flow {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

inline void png_append(png_structp png, png_bytep data, png_size_t n)
{
  std::vector<unsigned char>* out = static_cast<std::vector<unsigned char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}
inline void png_no_flush(png_structp) {}
/// libpng's error handler without the message on stderr (the library never prints)
inline void png_quiet_error(png_structp png, png_const_charp) { png_longjmp(png, 1); }
inline void png_quiet_warning(png_structp, png_const_charp) {}

struct Png_source
{
  const std::vector<unsigned char>* bytes;
  std::size_t at;
};
inline void png_take(png_structp png, png_bytep data, png_size_t n)
{
  Png_source* s = static_cast<Png_source*>(png_get_io_ptr(png));
  if(s->at + n > s->bytes->size()) png_error(png, "truncated PNG");
  for(png_size_t i = 0; i < n; ++i) data[i] = (*s->bytes)[s->at + i];
  s->at += n;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgRicciFlowRef
encodes `image` as an 8-bit RGB PNG (no interlacing, default compression) into `out`.
\returns false if the image is empty or libpng fails (`out` is then empty)
*/
inline bool encode_png(const Image& image, std::vector<unsigned char>& out)
{
  out.clear();
  if(image.empty() || image.pixels.size() != 3 * image.width * image.height) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, internal::png_quiet_error, internal::png_quiet_warning);
  if(png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if(info == nullptr) { png_destroy_write_struct(&png, nullptr); return false; }
  std::vector<png_bytep> rows(image.height);
  if(setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    out.clear();
    return false;
  }
  png_set_write_fn(png, &out, internal::png_append, internal::png_no_flush);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  for(std::size_t y = 0; y < image.height; ++y)
    rows[y] = const_cast<png_bytep>(image.pixels.data() + 3 * image.width * y);
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

/*!
\ingroup PkgRicciFlowRef
writes `image` as an 8-bit RGB PNG file.
\returns `Status::OK`, `Status::INVALID_PARAMETER` for an empty image, or
`Status::FILE_NOT_WRITABLE` (an incomplete file is removed)
*/
inline Status write_png(const std::string& filename, const Image& image)
{
  std::vector<unsigned char> bytes;
  if(!encode_png(image, bytes)) return Status::INVALID_PARAMETER;
  std::FILE* f = std::fopen(filename.c_str(), "wb");
  if(f == nullptr) return Status::FILE_NOT_WRITABLE;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if(std::fclose(f) != 0 || !ok) { std::remove(filename.c_str()); return Status::FILE_NOT_WRITABLE; }
  return Status::OK;
}

/*!
\ingroup PkgRicciFlowRef
decodes the PNG `bytes` into `image` (any bit depth and colour type, converted to 8-bit RGB;
alpha is dropped, grey is expanded).
\returns false if the bytes are not a PNG that libpng decodes (`image` is then empty)
*/
inline bool decode_png(const std::vector<unsigned char>& bytes, Image& image)
{
  image = Image();
  if(bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) return false;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, internal::png_quiet_error, internal::png_quiet_warning);
  if(png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if(info == nullptr) { png_destroy_read_struct(&png, nullptr, nullptr); return false; }
  internal::Png_source source{&bytes, 0};
  if(setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    image = Image();
    return false;
  }
  png_set_read_fn(png, &source, internal::png_take);
  png_read_png(png, info, PNG_TRANSFORM_STRIP_16 | PNG_TRANSFORM_PACKING | PNG_TRANSFORM_EXPAND | PNG_TRANSFORM_STRIP_ALPHA |
               PNG_TRANSFORM_GRAY_TO_RGB, nullptr);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  const png_byte channels = png_get_channels(png, info);
  png_bytepp rows = png_get_rows(png, info);
  if(channels != 3 || rows == nullptr) { png_destroy_read_struct(&png, &info, nullptr); return false; }
  image = Image(w, h);
  for(png_uint_32 y = 0; y < h; ++y)
    for(png_uint_32 x = 0; x < 3 * w; ++x) image.pixels[3 * std::size_t(w) * y + x] = rows[y][x];
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

/*!
\ingroup PkgRicciFlowRef
reads the PNG file `filename` into `image` (see `decode_png()`).
\returns `Status::OK`, `Status::FILE_NOT_READABLE`, or `Status::FILE_PARSE_ERROR`
*/
inline Status read_png(const std::string& filename, Image& image)
{
  std::FILE* f = std::fopen(filename.c_str(), "rb");
  if(f == nullptr) return Status::FILE_NOT_READABLE;
  std::vector<unsigned char> bytes;
  unsigned char buf[65536];
  std::size_t n;
  while((n = std::fread(buf, 1, sizeof buf, f)) > 0) bytes.insert(bytes.end(), buf, buf + n);
  std::fclose(f);
  return decode_png(bytes, image) ? Status::OK : Status::FILE_PARSE_ERROR;
}

} // namespace IO
} // namespace Ricci_flow
} // namespace CGAL

#endif // CGAL_RICCI_FLOW_IO_WRITE_PNG_H
