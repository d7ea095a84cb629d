// Uses the installed library's three layers: a triangulation (Tessera::tessera) written as
// Triangle's files and read back (Tessera::io). Exits non-zero if anything is off.
#include <cstdio>
#include <filesystem>
#include <vector>

#include <tessera/delaunay2.hpp>
#include <tessera/io.hpp>

int main() {
  const std::vector<double> xy = {0, 0, 2, 0, 2, 2, 0, 2, 1, 1};
  const tessera::Delaunay2 dt(xy);
  const bool valid = tessera::validate(dt).ok() && dt.triangle_count() == 4;
  const auto path = std::filesystem::temp_directory_path() / "tessera-consumer.node";
  tessera::PointSet points;
  bool io = false;
  try {
    tessera::WriteOptions options;
    options.format = tessera::OutputFormat::node;
    tessera::write_triangulation(path.string(), dt, options);
    points = tessera::read_points(path.string());
    io = points.size() == 5;
  } catch (const tessera::Error& e) {
    std::printf("consumer_all: %s\n", e.what());
  }
  std::filesystem::remove(path);
  std::printf("consumer_all: triangulation %s, files %s\n", valid ? "ok" : "WRONG", io ? "ok" : "WRONG");
  return valid && io ? 0 : 1;
}
