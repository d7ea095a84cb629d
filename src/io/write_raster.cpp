// Rasters (ESRI ASCII grids, PNG pictures through libpng) and interpolated values.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <vector>

#include "atomic_file.hpp"
#include "tessera/interpolate.hpp"
#include "tessera/io.hpp"

namespace tessera {
namespace {

// A perceptual scale from dark blue to yellow (viridis, sampled at nine stops).
void colour(double t, unsigned char* rgb) {
  static constexpr unsigned char kStops[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                                 {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                                 {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  const double s = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(s));
  const double f = s - i;
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<unsigned char>(std::lround(kStops[i][c] * (1 - f) + kStops[i + 1][c] * f));
}

// libpng's output callback. An exception must not unwind through libpng's C frames: a
// failed write becomes libpng's own error (a longjmp back to write_raster).
void png_write_to(png_structp png, png_bytep data, png_size_t length) {
  try {
    static_cast<io_detail::AtomicFile*>(png_get_io_ptr(png))->bytes(data, length);
  } catch (...) {
    png_error(png, "write failed");
  }
}
void png_flush_nothing(png_structp) {}

// libpng reports errors by longjmp back here: this function creates nothing with a
// destructor and changes no variable after setjmp.
bool encode_png(io_detail::AtomicFile& out, std::size_t width, std::size_t height, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &out, png_write_to, png_flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_raster(const std::string& path, const RasterView& raster, const WriteOptions& options) {
  const OutputFormat format = output_format(path, options.format, Content::raster);
  if (raster.values.size() != raster.ncols * raster.nrows || raster.ncols == 0 || raster.nrows == 0)
    throw OutputError(path + ": a raster needs ncols x nrows > 0 values");
  io_detail::AtomicFile out(path);
  if (format == OutputFormat::asc) {
    out.text("ncols ").integer(static_cast<std::int64_t>(raster.ncols)).text("\nnrows ")
        .integer(static_cast<std::int64_t>(raster.nrows)).text("\nxllcorner ").real(raster.x).text("\nyllcorner ")
        .real(raster.y).text("\ncellsize ").real(raster.cell).text("\nNODATA_value -9999\n");
    for (std::size_t r = 0; r < raster.nrows; ++r) {
      for (std::size_t c = 0; c < raster.ncols; ++c) {
        const double v = raster.values[r * raster.ncols + c];
        if (c) out.ch(' ');
        if (std::isnan(v)) out.text("-9999");
        else out.real(v);
      }
      out.ch('\n');
    }
    out.commit();
    return;
  }
  double lo = INFINITY, hi = -INFINITY;
  for (const double v : raster.values)
    if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  const double span = hi > lo ? hi - lo : 1.0;
  // The whole picture first: after setjmp below nothing may change but libpng's state.
  std::vector<unsigned char> pixels(4 * raster.ncols * raster.nrows);
  std::vector<png_bytep> rows(raster.nrows);
  for (std::size_t r = 0; r < raster.nrows; ++r) {
    rows[r] = &pixels[4 * raster.ncols * r];
    for (std::size_t c = 0; c < raster.ncols; ++c) {
      const double v = raster.values[r * raster.ncols + c];
      unsigned char* p = rows[r] + 4 * c;
      if (std::isnan(v)) {
        p[0] = p[1] = p[2] = p[3] = 0;
      } else {
        colour((v - lo) / span, p);
        p[3] = 255;
      }
    }
  }
  if (!encode_png(out, raster.ncols, raster.nrows, rows.data())) throw OutputError(path + ": the PNG encoder failed");
  out.commit();
}

void write_interpolated(const std::string& path, std::span<const double> queries,
                        std::span<const Interpolated> values) {
  if (queries.size() != 2 * values.size()) throw OutputError(path + ": one value per query point is needed");
  io_detail::AtomicFile out(path);
  out.text("# x y value dx dy (nan outside the convex hull of the data)\n");
  auto number = [&](double v) -> io_detail::AtomicFile& { return std::isnan(v) ? out.text("nan") : out.real(v); };
  for (std::size_t k = 0; k < values.size(); ++k) {
    out.real(queries[2 * k]).ch(' ').real(queries[2 * k + 1]).ch(' ');
    number(values[k].value).ch(' ');
    number(values[k].gradient[0]).ch(' ');
    number(values[k].gradient[1]).ch('\n');
  }
  out.commit();
}

}  // namespace tessera
