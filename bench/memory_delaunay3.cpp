// Peak memory of a Delaunay3 build, beyond the input coordinates: the growth of the peak
// resident set size (getrusage) across the build, per point. Run it alone: the figure is
// of this process. Usage: memory_delaunay3 [n [threads [weighted]]] (default 10^6 uniform
// points in the cube, one thread per core; "weighted": a Regular3 of the points with
// weights uniform in [0, 1e-4], bench_regular's input, the weights counted in).
#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "tessera/delaunay3.hpp"
#include "tessera/regular3.hpp"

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
  const bool weighted = argc > 3 && std::string_view(argv[3]) == "weighted";
  std::vector<double> w;
  if (weighted) {
    w.resize(n);
    for (double& v : w) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      v = static_cast<double>(s >> 11) * 0x1p-53 * 1e-4;
    }
  }
  const long before = peak_kib();
  std::size_t tetrahedra = 0;
  if (weighted) {
    const tessera::Regular3 rt(xyz, w, {.seed = 0, .threads = threads});
    tetrahedra = rt.tetrahedron_count();
  } else {
    const tessera::Delaunay3 dt(xyz, {.seed = 0, .threads = threads});
    tetrahedra = dt.tetrahedron_count();
  }
  const long after = peak_kib();
  std::printf("%zu points, %u threads, %zu tetrahedra: peak grew by %.1f MiB = %.1f bytes per point "
              "(the object keeps its own copy of the coordinates, 24 bytes per point, %s"
              "included)\n",
              n, threads, tetrahedra, static_cast<double>(after - before) / 1024.0,
              static_cast<double>(after - before) * 1024.0 / static_cast<double>(n),
              weighted ? "and of the weights, 8, " : "");
}
