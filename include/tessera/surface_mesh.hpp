// An indexed triangle surface and what it is topologically (issue 20's SurfaceMesh, begun
// for the reconstruction checks): components, boundary loops, non-manifold edges and
// vertices, orientation, Euler characteristic and genus. Purely combinatorial: exact.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace tessera {

struct SurfaceTopology {
  std::size_t vertices = 0;  // used by some triangle
  std::size_t edges = 0, triangles = 0;
  std::size_t degenerate_triangles = 0;  // a vertex repeated (left out of the rest)
  std::size_t boundary_edges = 0;        // of one triangle
  std::size_t non_manifold_edges = 0;    // of more than two triangles
  std::size_t non_manifold_vertices = 0; // more than one fan of triangles around them
  std::size_t misoriented_edges = 0;     // two triangles using it in the same direction
  std::size_t components = 0;            // connected through edges
  std::size_t boundary_loops = 0;        // cycles of boundary edges (on a manifold)
  long euler_characteristic = 0;         // V - E + F
  // Closed: no boundary edge. A closed, manifold, consistently oriented surface is
  // watertight; then genus[c] = (2 - chi_c) / 2 per component, sorted.
  bool closed() const noexcept { return boundary_edges == 0 && triangles > 0; }
  bool manifold() const noexcept { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
  bool oriented() const noexcept { return misoriented_edges == 0; }
  bool watertight() const noexcept { return closed() && manifold() && oriented(); }
  std::vector<int> genus;
};

class SurfaceMesh {
public:
  SurfaceMesh() = default;
  // Coordinates (x, y, z per vertex) and three vertex indices per triangle; throws
  // std::invalid_argument for an index past the vertices.
  SurfaceMesh(std::vector<double> xyz, std::vector<std::uint32_t> triangles);

  std::size_t vertex_count() const noexcept { return xyz_.size() / 3; }
  std::size_t triangle_count() const noexcept { return triangles_.size() / 3; }
  std::span<const double> points() const noexcept { return xyz_; }
  std::span<const std::uint32_t> triangles() const noexcept { return triangles_; }

  SurfaceTopology topology() const;
  // The enclosed volume by the divergence theorem (positive when oriented outward; for a
  // closed oriented surface).
  double signed_volume() const;

private:
  std::vector<double> xyz_;
  std::vector<std::uint32_t> triangles_;
};

}  // namespace tessera
