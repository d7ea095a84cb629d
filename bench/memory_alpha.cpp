// Peak memory of an alpha complex against that of its triangulation (issue 18: the complex
// at most 2x the triangulation). In one process: the growth of the peak resident set size
// (getrusage) across the Delaunay3 (or Regular3) build, then across the AlphaComplex built
// from it while it is still alive (the complex copies what it needs, so this is its whole
// cost, working memory included), then across persistence(). Run it alone.
// Usage: memory_alpha [n [weighted]] (default 10^6 uniform points in the unit cube; weighted:
// weights uniform in [0, 1e-4), bench_alpha's input). One thread.
#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <vector>

#include "tessera/alpha.hpp"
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
  const bool weighted = argc > 2 && std::string_view(argv[2]) == "weighted";
  std::vector<double> xyz(3 * n), w(weighted ? n : 0);
  std::uint64_t s = 12345;
  auto next = [&] {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * 0x1p-53;
  };
  for (double& v : xyz) v = next();
  for (double& v : w) v = 1e-4 * next();

  const tessera::Delaunay3Options options{.seed = 0, .threads = 1};
  const long start = peak_kib();
  std::optional<tessera::Delaunay3> dt;
  std::optional<tessera::Regular3> rt;
  if (weighted) rt.emplace(xyz, w, options);
  else dt.emplace(xyz, options);
  const long built = peak_kib();
  const tessera::AlphaComplex ac = weighted ? tessera::AlphaComplex(*rt) : tessera::AlphaComplex(*dt);
  const long complex = peak_kib();
  const std::size_t pairs = ac.persistence().size();
  const long persistence = peak_kib();

  const auto mib = [](long kib) { return static_cast<double>(kib) / 1024.0; };
  const auto per_point = [n](long kib) { return static_cast<double>(kib) * 1024.0 / static_cast<double>(n); };
  std::printf("%zu points%s, %zu simplices, %zu persistence pairs\n", n, weighted ? " (weighted)" : "", ac.size(),
              pairs);
  std::printf("triangulation: peak grew by %.1f MiB = %.1f bytes per point\n", mib(built - start),
              per_point(built - start));
  std::printf("alpha complex: peak grew by %.1f MiB more = %.1f bytes per point\n", mib(complex - built),
              per_point(complex - built));
  std::printf("persistence: peak grew by %.1f MiB more = %.1f bytes per point\n", mib(persistence - complex),
              per_point(persistence - complex));
  std::printf("complex / triangulation: %.2f\n", static_cast<double>(complex - built) / static_cast<double>(built - start));
}
