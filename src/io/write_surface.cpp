// Triangle surfaces (reconstructed surfaces) to the mesh formats.
#include "io/writers.hpp"
#include "tessera/io.hpp"

namespace tessera {

void write_surface(const std::string& path, std::span<const double> xyz, std::span<const std::uint32_t> triangles,
                   const std::string& description, const WriteOptions& options) {
  const OutputFormat format = output_format(path, options.format, Content::surface);
  const std::size_t n = xyz.size() / 3;
  for (const std::uint32_t v : triangles)
    if (v >= n)
      throw OutputError(path + ": triangle corner " + std::to_string(v) + " is not one of the " + std::to_string(n) +
                        " vertices");
  std::vector<double> xy(2 * n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    xy[2 * i] = xyz[3 * i];
    xy[2 * i + 1] = xyz[3 * i + 1];
    z[i] = xyz[3 * i + 2];
  }
  io_detail::PolygonMesh mesh;
  mesh.xy = xy;
  mesh.z = z;
  for (std::size_t f = 0; f <= triangles.size() / 3; ++f) mesh.offsets.push_back(static_cast<std::uint32_t>(3 * f));
  mesh.indices.assign(triangles.begin(), triangles.end());
  mesh.description = description;
  io_detail::write_polygon_mesh(path, format, mesh);
}

}  // namespace tessera
