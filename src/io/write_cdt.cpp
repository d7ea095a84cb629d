// Constrained triangulations and meshes (Cdt2): Triangle's files with boundary markers and
// regional attributes, medit, and the polygon-mesh formats and pictures the other writers share.
#include <algorithm>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "tessera/cdt2.hpp"
#include "tessera/io.hpp"
#include "writers.hpp"

namespace tessera {
namespace {

using io_detail::AtomicFile;

struct Edge {
  std::uint32_t a, b;
  int marker;
};

// Every edge of the domain once, marked as Triangle marks them: a constrained edge with its
// marker (1 on the boundary when it has none, which constrained_edge_markers decides), an
// unconstrained edge on the domain's boundary (the hull, --hull) with 1, the others 0.
std::vector<Edge> domain_edges(const Cdt2& cdt) {
  const auto tri = cdt.tds().raw_triangles();
  const auto adj = cdt.tds().raw_adjacency();
  const auto constraint = cdt.raw_constraints();
  const auto region = cdt.raw_regions();
  const std::vector<std::uint32_t> ce = cdt.constrained_edges();
  const std::vector<int> cm = cdt.constrained_edge_markers();
  std::vector<std::pair<std::uint64_t, int>> marks(cm.size());
  for (std::size_t k = 0; k < cm.size(); ++k) marks[k] = {(std::uint64_t{ce[2 * k]} << 32) | ce[2 * k + 1], cm[k]};
  std::sort(marks.begin(), marks.end());
  std::vector<Edge> edges;
  for (std::size_t t = 0; t < region.size(); ++t) {
    if (region[t] < 0) continue;
    for (std::size_t i = 0; i < 3; ++i) {
      const std::size_t u = cdt.tds().neighbor(static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(i));
      const bool inside = region[u] >= 0;
      if (inside && u < t) continue;
      const std::uint32_t a = tri[3 * t + (i + 1) % 3], b = tri[3 * t + (i + 2) % 3];
      int marker = inside ? 0 : 1;
      if (constraint[3 * t + i] != kNone) {
        const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
        const auto it = std::lower_bound(marks.begin(), marks.end(), std::pair<std::uint64_t, int>{key, INT32_MIN});
        if (it != marks.end() && it->first == key) marker = it->second;
      }
      edges.push_back({a, b, marker});
    }
  }
  return edges;
}

std::vector<int> vertex_markers(const Cdt2& cdt, std::span<const int> own) {
  std::vector<int> markers = cdt.vertex_markers();
  for (std::size_t v = 0; v < own.size() && v < markers.size(); ++v)
    if (own[v] != 0) markers[v] = own[v];
  return markers;
}

void write_triangle_files(const std::string& path, OutputFormat format, const Cdt2& cdt, const CdtWriteOptions& o) {
  const std::int64_t base = o.first_index;
  auto number = [&](std::uint32_t v) { return v == kNone ? std::int64_t{-1} : std::int64_t{v} + base; };
  AtomicFile out(path);
  switch (format) {
    case OutputFormat::node: {
      const auto xy = cdt.points();
      const std::size_t n = cdt.point_count();
      const std::vector<int> markers = vertex_markers(cdt, o.point_markers);
      // The vertex attributes (interpolated for Steiner points), as Triangle writes them.
      const std::size_t k = cdt.attribute_count();
      const auto attributes = cdt.vertex_attributes();
      out.integer(static_cast<std::int64_t>(n)).text(" 2 ").integer(static_cast<std::int64_t>(k)).text(o.markers ? " 1\n" : " 0\n");
      for (std::size_t v = 0; v < n; ++v) {
        out.integer(static_cast<std::int64_t>(v) + base).ch(' ').real(xy[2 * v]).ch(' ').real(xy[2 * v + 1]);
        for (std::size_t j = 0; j < k; ++j) out.ch(' ').real(attributes[k * v + j]);
        if (o.markers) out.ch(' ').integer(markers[v]);
        out.ch('\n');
      }
      break;
    }
    case OutputFormat::ele: {
      const std::vector<std::uint32_t> tri = cdt.triangles();
      const std::vector<double> attributes = o.attributes ? cdt.triangle_attributes() : std::vector<double>{};
      out.integer(static_cast<std::int64_t>(tri.size() / 3)).text(o.attributes ? " 3 1\n" : " 3 0\n");
      for (std::size_t t = 0; t < tri.size() / 3; ++t) {
        out.integer(static_cast<std::int64_t>(t) + base);
        for (std::size_t i = 0; i < 3; ++i) out.ch(' ').integer(number(tri[3 * t + i]));
        if (o.attributes) out.ch(' ').real(attributes[t]);
        out.ch('\n');
      }
      break;
    }
    case OutputFormat::neigh: {
      // Triangle writes -1 for "no neighbour" whatever the numbering base.
      const std::vector<std::uint32_t> nb = cdt.neighbors();
      out.integer(static_cast<std::int64_t>(nb.size() / 3)).text(" 3\n");
      for (std::size_t t = 0; t < nb.size() / 3; ++t) {
        out.integer(static_cast<std::int64_t>(t) + base);
        for (std::size_t i = 0; i < 3; ++i) out.ch(' ').integer(number(nb[3 * t + i]));
        out.ch('\n');
      }
      break;
    }
    case OutputFormat::edge: {
      const std::vector<Edge> edges = domain_edges(cdt);
      out.integer(static_cast<std::int64_t>(edges.size())).text(o.markers ? " 1\n" : " 0\n");
      for (std::size_t e = 0; e < edges.size(); ++e) {
        out.integer(static_cast<std::int64_t>(e) + base).ch(' ').integer(number(edges[e].a)).ch(' ').integer(number(edges[e].b));
        if (o.markers) out.ch(' ').integer(edges[e].marker);
        out.ch('\n');
      }
      break;
    }
    default: {  // poly: the vertices are in the .node file (count 0), as Triangle writes it
      const std::vector<std::uint32_t> ce = cdt.constrained_edges();
      const std::vector<int> cm = cdt.constrained_edge_markers();
      out.text(o.markers ? "0 2 0 1\n" : "0 2 0 0\n");
      out.integer(static_cast<std::int64_t>(cm.size())).text(o.markers ? " 1\n" : " 0\n");
      for (std::size_t e = 0; e < cm.size(); ++e) {
        out.integer(static_cast<std::int64_t>(e) + base).ch(' ').integer(number(ce[2 * e])).ch(' ').integer(number(ce[2 * e + 1]));
        if (o.markers) out.ch(' ').integer(cm[e]);
        out.ch('\n');
      }
      const Domain2& domain = cdt.domain();
      out.integer(static_cast<std::int64_t>(domain.holes.size() / 2)).ch('\n');
      for (std::size_t h = 0; h < domain.holes.size() / 2; ++h)
        out.integer(static_cast<std::int64_t>(h) + base).ch(' ').real(domain.holes[2 * h]).ch(' ').real(domain.holes[2 * h + 1]).ch('\n');
      if (!domain.regions.empty()) {
        out.integer(static_cast<std::int64_t>(domain.regions.size())).ch('\n');
        for (std::size_t r = 0; r < domain.regions.size(); ++r) {
          const Region2& g = domain.regions[r];
          out.integer(static_cast<std::int64_t>(r) + base).ch(' ').real(g.x).ch(' ').real(g.y).ch(' ').real(g.attribute)
              .ch(' ').real(g.max_area).ch('\n');
        }
      }
    }
  }
  out.commit();
}

// medit (INRIA): 1-based; the last number of each element is its reference: vertex and edge
// markers, triangle regions.
void write_medit(const std::string& path, const Cdt2& cdt, const CdtWriteOptions& o) {
  const auto xy = cdt.points();
  const std::size_t n = cdt.point_count();
  const std::vector<int> markers = vertex_markers(cdt, o.point_markers);
  const std::vector<std::uint32_t> ce = cdt.constrained_edges();
  const std::vector<int> cm = cdt.constrained_edge_markers();
  AtomicFile out(path);
  out.text("MeshVersionFormatted 2\nDimension 2\nVertices\n").integer(static_cast<std::int64_t>(n)).ch('\n');
  for (std::size_t v = 0; v < n; ++v) out.real(xy[2 * v]).ch(' ').real(xy[2 * v + 1]).ch(' ').integer(markers[v]).ch('\n');
  out.text("Edges\n").integer(static_cast<std::int64_t>(cm.size())).ch('\n');
  for (std::size_t e = 0; e < cm.size(); ++e)
    out.integer(std::int64_t{ce[2 * e]} + 1).ch(' ').integer(std::int64_t{ce[2 * e + 1]} + 1).ch(' ').integer(cm[e]).ch('\n');
  const auto tri = cdt.tds().raw_triangles();
  const auto region = cdt.raw_regions();
  out.text("Triangles\n").integer(static_cast<std::int64_t>(cdt.triangle_count())).ch('\n');
  for (std::size_t t = 0; t < region.size(); ++t) {
    if (region[t] < 0) continue;
    for (std::size_t i = 0; i < 3; ++i) out.integer(std::int64_t{tri[3 * t + i]} + 1).ch(' ');
    out.integer(region[t]).ch('\n');
  }
  out.text("End\n");
  out.commit();
}

}  // namespace

void write_cdt(const std::string& path, const Cdt2& cdt, const CdtWriteOptions& options) {
  const OutputFormat format = output_format(path, options.format, Content::constrained_triangulation);
  const std::string title = options.title.empty() ? "constrained Delaunay triangulation" : options.title;
  switch (format) {
    case OutputFormat::node:
    case OutputFormat::ele:
    case OutputFormat::neigh:
    case OutputFormat::edge:
    case OutputFormat::poly: return write_triangle_files(path, format, cdt, options);
    case OutputFormat::mesh: return write_medit(path, cdt, options);
    case OutputFormat::svg: {
      const std::vector<std::uint32_t> tri = cdt.triangles();
      const std::vector<std::uint32_t> ce = cdt.constrained_edges();
      SvgPicture picture;
      picture.graph_points = cdt.points();
      picture.graph_edges = ce;
      picture.graph_triangles = tri;
      picture.sites = cdt.point_count() <= 5000;  // beyond, the dots hide the mesh
      picture.title = title + ": " + std::to_string(tri.size() / 3) + " triangles, " + std::to_string(cdt.point_count()) + " vertices";
      return write_svg(path, picture);
    }
    case OutputFormat::geojson: {
      const std::vector<std::uint32_t> tri = cdt.triangles();
      const auto xy = cdt.points();
      return io_detail::write_polygon_features(path, tri.size() / 3, "triangle", [&](std::size_t t, std::vector<double>& ring) {
        for (std::size_t i = 0; i < 3; ++i) {
          ring.push_back(xy[2 * tri[3 * t + i]]);
          ring.push_back(xy[2 * tri[3 * t + i] + 1]);
        }
      });
    }
    case OutputFormat::off:
    case OutputFormat::ply:
    case OutputFormat::ply_binary:
    case OutputFormat::obj:
    case OutputFormat::vtu: {
      io_detail::PolygonMesh mesh;
      mesh.xy = cdt.points();
      mesh.indices = cdt.triangles();
      mesh.offsets.resize(mesh.indices.size() / 3 + 1);
      for (std::size_t f = 0; f < mesh.offsets.size(); ++f) mesh.offsets[f] = static_cast<std::uint32_t>(3 * f);
      // The region of each triangle: 0 outside every region, k for region k-1 (as in .mesh).
      for (const std::int32_t r : cdt.raw_regions())
        if (r >= 0) mesh.labels.push_back(static_cast<std::uint32_t>(r));
      mesh.label_name = "region";
      mesh.description = "tessera: " + title + ", " + std::to_string(cdt.point_count()) + " vertices, " +
                         std::to_string(mesh.labels.size()) + " triangles";
      return io_detail::write_polygon_mesh(path, format, mesh);
    }
    default: break;  // output_format refused the others
  }
}

}  // namespace tessera
