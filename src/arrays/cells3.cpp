// A Voronoi3's cells as flat arrays (arrays.hpp: cell_arrays).
#include <algorithm>

#include "tessera/arrays.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera {

CellArrays3 cell_arrays(const Voronoi3& cells) {
  CellArrays3 a;
  const bool geometry = cells.has_geometry();
  const std::size_t n = cells.size();
  a.volumes.assign(cells.volumes().begin(), cells.volumes().end());
  a.representative.assign(cells.representative().begin(), cells.representative().end());
  a.centroids.resize(3 * n);
  a.vertex_offsets.assign(1, 0);
  a.face_offsets.assign(1, 0);
  a.loop_offsets.assign(1, 0);
  a.neighbor_offsets.assign(1, 0);
  std::size_t total_vertices = 0, total_faces = 0, total_loop = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total_faces += cells.neighbors(i).size();
    if (!geometry) continue;
    const Cell3 c = cells.cell(i);
    total_vertices += c.vertices.size();
    total_loop += c.loop.size();
  }
  a.vertices.reserve(total_vertices);
  a.face_neighbors.reserve(total_faces);
  a.loops.reserve(total_loop);
  std::vector<std::int32_t> across;
  for (std::size_t i = 0; i < n; ++i) {
    const auto face_neighbor = cells.neighbors(i);
    if (geometry) {
      const Cell3 c = cells.cell(i);
      a.vertices.insert(a.vertices.end(), c.vertices.begin(), c.vertices.end());
      a.vertex_offsets.push_back(static_cast<std::int64_t>(a.vertices.size() / 3));
      for (std::size_t f = 0; f < c.face_count(); ++f) {
        const auto loop = c.face(f);
        a.loops.insert(a.loops.end(), loop.begin(), loop.end());
        a.loop_offsets.push_back(static_cast<std::int64_t>(a.loops.size()));
      }
    }
    a.face_neighbors.insert(a.face_neighbors.end(), face_neighbor.begin(), face_neighbor.end());
    a.face_offsets.push_back(static_cast<std::int64_t>(a.face_neighbors.size()));
    across.clear();
    for (const std::int32_t j : face_neighbor)
      if (j >= 0) across.push_back(j);
    std::sort(across.begin(), across.end());
    // A neighbour across two faces (only where rounding split one) counts once.
    across.erase(std::unique(across.begin(), across.end()), across.end());
    a.neighbors.insert(a.neighbors.end(), across.begin(), across.end());
    a.neighbor_offsets.push_back(static_cast<std::int64_t>(a.neighbors.size()));
    const auto g = cells.centroid(i);
    std::copy(g.begin(), g.end(), &a.centroids[3 * i]);
  }
  return a;
}

}  // namespace tessera
