// Peak memory of a Delaunay2 build, beyond the input coordinates: the growth of the peak
// resident set size (getrusage) across the build, per point. Each way of handing over the
// points is measured in a process of its own (a fork), since the peak only ever grows.
// Usage: memory_delaunay2 [n] (default 10^6 uniform points).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

#include "bench_points.hpp"
#include "tessera/delaunay2.hpp"

namespace {

long peak_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

void report(const char* how, std::size_t n, const tessera::Delaunay2& dt, long before) {
  const long grew = peak_kib() - before;
  std::printf("%-44s %zu points, %zu triangles: peak grew by %.1f MiB = %.1f bytes per point\n",
              how, n, dt.triangle_count(), static_cast<double>(grew) / 1024.0,
              static_cast<double>(grew) * 1024.0 / static_cast<double>(n));
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1000000;
  std::fflush(stdout);
  for (const bool moved : {true, false}) {
    const pid_t child = fork();
    if (child < 0) return 1;
    if (child == 0) {
      std::vector<double> xy = tessera::bench::uniform_points(n);
      const long before = peak_kib();
      if (moved) {
        const tessera::Delaunay2 dt(std::move(xy));
        report("vector moved in (no copy of the points):", n, dt, before);
      } else {
        const tessera::Delaunay2 dt(xy);
        report("span (the object copies the points, 16 B):", n, dt, before);
      }
      std::fflush(stdout);
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return 1;
  }
}
