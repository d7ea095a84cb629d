// Peak memory of a Delaunay3 build, beyond the input coordinates: the growth of the peak
// resident set size (getrusage) across the build, per point. Run it alone: the figure is
// of this process. Usage: memory_delaunay3 [n [threads]] (default 10^6 uniform points in
// the cube, one thread per core).
#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "tessera/delaunay3.hpp"

namespace {
long peak_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}
}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  std::vector<double> xyz(3 * n);
  std::uint64_t s = 12345;
  for (double& v : xyz) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    v = static_cast<double>(s >> 11) * 0x1p-53;
  }
  const unsigned threads = argc > 2 ? static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10)) : 0;
  const long before = peak_kib();
  tessera::Delaunay3 dt(xyz, {.seed = 0, .threads = threads});
  const long after = peak_kib();
  std::printf("%zu points, %u threads, %zu tetrahedra: peak grew by %.1f MiB = %.1f bytes per point "
              "(the object keeps its own copy of the coordinates, 24 bytes per point, "
              "included)\n",
              n, threads, dt.tetrahedron_count(), static_cast<double>(after - before) / 1024.0,
              static_cast<double>(after - before) * 1024.0 / static_cast<double>(n));
}
