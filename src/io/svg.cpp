// Pictures: the data scaled so that the larger side is 1000 px, y pointing up as in the data.
// Coordinates are written in pixels (not through an SVG transform), so line widths and dot
// sizes stay in pixels whatever the data's scale, and two decimals are enough.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "atomic_file.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/io.hpp"

namespace tessera {
namespace {

constexpr double kSide = 1000.0;
constexpr double kMargin = 20.0;

struct Bounds {
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  double xmax = -xmin, ymax = -xmin;
  void add(double x, double y) {
    xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  }
  void add_all(std::span<const double> xy) {
    for (std::size_t i = 0; i + 1 < xy.size(); i += 2) add(xy[i], xy[i + 1]);
  }
};

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

class Canvas {
public:
  explicit Canvas(Bounds b) : b_(b) {
    // One point, or points on an axis-parallel line, still get a picture of finite scale.
    double w = b.xmax - b.xmin, h = b.ymax - b.ymin;
    if (!(w > 0) && !(h > 0)) w = h = 1;
    scale_ = kSide / std::max(w, h);
    if (!std::isfinite(scale_)) scale_ = 1;  // a span beyond the double range
    width_ = std::max(w, 0.0) * scale_ + 2 * kMargin;
    height_ = std::max(h, 0.0) * scale_ + 2 * kMargin;
  }
  double width() const { return width_; }
  double height() const { return height_; }
  double x(double v) const { return kMargin + (v - b_.xmin) * scale_; }
  double y(double v) const { return height_ - kMargin - (v - b_.ymin) * scale_; }

private:
  Bounds b_;
  double scale_ = 1, width_ = 0, height_ = 0;
};

// A path command: 'M' or 'L' and the point in pixels.
void path_to(io_detail::AtomicFile& out, const Canvas& c, char command, double x, double y) {
  out.ch(command).fixed(c.x(x), 2).ch(' ').fixed(c.y(y), 2);
}

}  // namespace

void write_svg(const std::string& path, const SvgPicture& picture) {
  const Delaunay2* dt = picture.triangulation;
  const CellsView* cells = picture.cells;
  std::span<const double> sites = dt              ? dt->points()
                                  : cells         ? cells->sites
                                                  : picture.graph_points;

  Bounds bounds;
  bounds.add_all(sites);
  if (cells) {
    bounds.add_all(cells->xy);
    bounds.add_all(cells->clip_polygon);
    if (cells->box) {
      bounds.add((*cells->box)[0], (*cells->box)[1]);
      bounds.add((*cells->box)[2], (*cells->box)[3]);
    }
  }
  if (!(bounds.xmin <= bounds.xmax)) bounds.add(0, 0);
  const Canvas canvas(bounds);

  // Sizes follow the typical spacing of the sites, so that dense pictures stay readable.
  const double spacing = kSide / std::sqrt(std::max<double>(1.0, static_cast<double>(sites.size() / 2)));
  const double line = std::clamp(spacing * 0.025, 0.15, 1.2);
  const double radius = std::clamp(spacing * 0.08, 0.5, 3.5);

  io_detail::AtomicFile out(path);
  out.text("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"")
      .fixed(canvas.width(), 0).text("\" height=\"").fixed(canvas.height(), 0).text("\" viewBox=\"0 0 ")
      .fixed(canvas.width(), 0).ch(' ').fixed(canvas.height(), 0).text("\">\n<title>").text(escaped(picture.title))
      .text("</title>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");

  if (cells) {
    const std::size_t count = cells->size();
    out.text("<g id=\"cells\" stroke=\"#4a4a4a\" stroke-width=\"").fixed(line, 2).text("\" stroke-linejoin=\"round\">\n");
    for (std::size_t c = 0; c < count; ++c) {
      if (!cells->distinct(c)) continue;
      const std::uint32_t begin = cells->offsets[c], end = cells->offsets[c + 1];
      // The golden angle spreads the hues of neighbouring ids around the colour wheel.
      const double hue = std::fmod(static_cast<double>(c) * 137.508, 360.0);
      out.text("<path fill=\"hsl(").fixed(hue, 0).text(",60%,85%)\" d=\"");
      for (std::uint32_t k = begin; k < end; ++k) path_to(out, canvas, k == begin ? 'M' : 'L', cells->xy[2 * k], cells->xy[2 * k + 1]);
      out.text("Z\"/>\n");
    }
    out.text("</g>\n");
    const std::span<const double> clip = cells->clip_polygon;
    if (cells->box || !clip.empty()) {
      out.text("<path id=\"clip\" fill=\"none\" stroke=\"#222\" stroke-width=\"").fixed(2 * line, 2).text("\" d=\"");
      if (cells->box) {
        const auto& bx = *cells->box;
        path_to(out, canvas, 'M', bx[0], bx[1]);
        path_to(out, canvas, 'L', bx[2], bx[1]);
        path_to(out, canvas, 'L', bx[2], bx[3]);
        path_to(out, canvas, 'L', bx[0], bx[3]);
      } else {
        for (std::size_t k = 0; k + 1 < clip.size(); k += 2) path_to(out, canvas, k ? 'L' : 'M', clip[k], clip[k + 1]);
      }
      out.text("Z\"/>\n");
    }
  }

  if (dt && dt->triangle_count() > 0) {
    const auto tri = dt->triangles();
    const auto nb = dt->neighbors();
    const auto xy = dt->points();
    out.text("<path id=\"edges\" fill=\"none\" stroke=\"#2b5797\" stroke-width=\"").fixed(line, 2)
        .text("\" stroke-linecap=\"round\" d=\"");
    for (std::size_t t = 0; t < tri.size() / 3; ++t)
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t u = nb[3 * t + i];
        if (u != kNone && u < t) continue;  // each edge once
        const std::uint32_t a = tri[3 * t + (i + 1) % 3], b = tri[3 * t + (i + 2) % 3];
        path_to(out, canvas, 'M', xy[2 * a], xy[2 * a + 1]);
        path_to(out, canvas, 'L', xy[2 * b], xy[2 * b + 1]);
      }
    out.text("\"/>\n");
  }
  if (!picture.graph_triangles.empty()) {
    // Each edge once: a triangle edge shared by two triangles is met in both directions.
    const auto xy = picture.graph_points;
    const auto tri = picture.graph_triangles;
    std::vector<std::uint64_t> edges;
    edges.reserve(tri.size());
    for (std::size_t t = 0; t + 2 < tri.size(); t += 3)
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t a = tri[t + i], b = tri[t + (i + 1) % 3];
        edges.push_back((std::uint64_t{std::min(a, b)} << 32) | std::max(a, b));
      }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    out.text("<path id=\"triangles\" fill=\"none\" stroke=\"#7f9cc7\" stroke-width=\"").fixed(line, 2)
        .text("\" stroke-linecap=\"round\" d=\"");
    for (const std::uint64_t e : edges) {
      const std::size_t a = e >> 32, b = e & 0xFFFFFFFFu;
      path_to(out, canvas, 'M', xy[2 * a], xy[2 * a + 1]);
      path_to(out, canvas, 'L', xy[2 * b], xy[2 * b + 1]);
    }
    out.text("\"/>\n");
  }
  if (!picture.graph_edges.empty()) {
    const auto xy = picture.graph_points;
    const auto e = picture.graph_edges;
    out.text("<path id=\"graph\" fill=\"none\" stroke=\"#2b5797\" stroke-width=\"").fixed(2 * line, 2)
        .text("\" stroke-linecap=\"round\" d=\"");
    for (std::size_t k = 0; k + 1 < e.size(); k += 2) {
      path_to(out, canvas, 'M', xy[2 * std::size_t{e[k]}], xy[2 * std::size_t{e[k]} + 1]);
      path_to(out, canvas, 'L', xy[2 * std::size_t{e[k + 1]}], xy[2 * std::size_t{e[k + 1]} + 1]);
    }
    out.text("\"/>\n");
  }
  if (dt) {
    const auto xy = dt->points();
    const auto hull = dt->hull();
    if (hull.size() > 1) {
      out.text("<path id=\"hull\" fill=\"none\" stroke=\"#1b2a49\" stroke-width=\"").fixed(2 * line, 2)
          .text("\" stroke-linejoin=\"round\" d=\"");
      for (std::size_t k = 0; k < hull.size(); ++k) path_to(out, canvas, k ? 'L' : 'M', xy[2 * hull[k]], xy[2 * hull[k] + 1]);
      out.text(dt->dimension() == 2 ? "Z\"/>\n" : "\"/>\n");
    }
  }

  if (picture.sites && !sites.empty()) {
    out.text("<g id=\"sites\" fill=\"#c0392b\">\n");
    for (std::size_t i = 0; i + 1 < sites.size(); i += 2) {
      out.text("<circle cx=\"").fixed(canvas.x(sites[i]), 2).text("\" cy=\"").fixed(canvas.y(sites[i + 1]), 2)
          .text("\" r=\"").fixed(radius, 2).text("\"/>\n");
    }
    out.text("</g>\n");
  }
  out.text("</svg>\n");
  out.commit();
}

}  // namespace tessera
