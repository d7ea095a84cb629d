// Alpha shapes, spectra and persistence diagrams to files.
#include <cmath>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/writers.hpp"
#include "tessera/io.hpp"

namespace tessera {

void write_alpha_shape(const std::string& path, const AlphaComplex& ac, const AlphaBoundary& boundary,
                       std::span<const double> points, const WriteOptions& options) {
  // A manifold boundary refers to copies of the input points.
  std::vector<double> copied;
  if (!boundary.copies.empty()) {
    const std::size_t d = static_cast<std::size_t>(ac.ambient_dimension());
    for (const std::uint32_t id : boundary.copies) copied.insert(copied.end(), &points[d * id], &points[d * id] + d);
    points = copied;
  }
  const std::size_t n = ac.ambient_dimension() == 3 ? points.size() / 3 : points.size() / 2;
  std::vector<double> xy(2 * n), z;
  if (ac.ambient_dimension() == 3) {
    z.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      xy[2 * i] = points[3 * i];
      xy[2 * i + 1] = points[3 * i + 1];
      z[i] = points[3 * i + 2];
    }
  } else {
    xy.assign(points.begin(), points.end());
  }
  // A shape in space is a triangle mesh unless its complex is flat (coplanar points: its
  // boundary is edges).
  if (ac.ambient_dimension() == 3 && ac.dimension() == 3) {
    const OutputFormat format = output_format(path, options.format, Content::surface);
    io_detail::PolygonMesh mesh;
    mesh.xy = xy;
    mesh.z = z;
    const std::size_t nf = boundary.facets.size() / 3;
    for (std::size_t f = 0; f <= nf; ++f) mesh.offsets.push_back(static_cast<std::uint32_t>(3 * f));
    mesh.indices = boundary.facets;
    for (std::size_t f = 0; f < nf; ++f) mesh.labels.push_back(f < boundary.regular_facets ? 1 : 0);
    mesh.label_name = "regular";
    mesh.description = boundary.copies.empty()
                           ? "alpha shape boundary: " + std::to_string(boundary.regular_facets) + " regular, " +
                                 std::to_string(nf - boundary.regular_facets) + " singular triangles"
                           : "alpha shape boundary, a 2-manifold: " + std::to_string(nf) + " triangles, " +
                                 std::to_string(boundary.split_edges) + " edges and " +
                                 std::to_string(boundary.split_vertices) + " vertices split";
    io_detail::write_polygon_mesh(path, format, mesh);
    return;
  }
  std::vector<std::uint32_t> edges;
  if (ac.dimension() == 2) edges = boundary.facets;
  WriteOptions graph = options;
  if (!z.empty()) graph.z = z;
  write_graph(path, xy, edges, "alpha shape boundary: " + std::to_string(edges.size() / 2) + " edges", graph);
}

void write_union_of_balls(const std::string& path, const UnionOfBalls& u, std::size_t first_index) {
  io_detail::AtomicFile out(path);
  out.text("# id area volume (in the plane: perimeter area); each ball's exposed boundary and its part in its power cell\n");
  for (std::size_t i = 0; i < u.ball_volume.size(); ++i)
    out.integer(static_cast<std::int64_t>(first_index + i)).ch(' ').real(u.ball_area[i]).ch(' ').real(u.ball_volume[i]).ch('\n');
  out.text("# total ").real(u.area).ch(' ').real(u.volume).ch('\n');
  out.commit();
}

void write_alpha_spectrum(const std::string& path, std::span<const double> values) {
  io_detail::AtomicFile out(path);
  for (const double v : values) out.real(v).ch('\n');
  out.commit();
}

void write_persistence(const std::string& path, std::span<const PersistencePair> pairs) {
  io_detail::AtomicFile out(path);
  out.text("# dimension birth death (squared radii; inf: never dies)\n");
  for (const PersistencePair& p : pairs) {
    out.integer(p.dimension).ch(' ').real(p.birth).ch(' ');
    if (std::isinf(p.death)) out.text("inf");
    else out.real(p.death);
    out.ch('\n');
  }
  out.commit();
}

}  // namespace tessera
