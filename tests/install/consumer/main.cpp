// Uses the installed kernel alone: exits non-zero if anything is off, and prints the signs
// of near-degenerate predicate cases so that consumers built with other flags (-march,
// -ffp-contract=fast, -O0: scripts/test) can be compared: the predicates are compiled in
// the library, with its flags, so every build must print the same line.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <vector>

#include <tessera/error.hpp>
#include <tessera/predicates.hpp>
#include <tessera/range.hpp>
#include <tessera/spatial_sort.hpp>

namespace {

// A deterministic stream of doubles in [0, 1).
struct Stream {
  std::uint64_t state = 0x243f6a8885a308d3ull;
  double next() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1p-53;
  }
};

struct Count {
  int negative = 0, zero = 0, positive = 0;
  void add(int s) { (s < 0 ? negative : s == 0 ? zero : positive)++; }
};

}  // namespace

int main() {
  const double a[] = {0, 0}, b[] = {1, 0}, c[] = {0, 1}, d[] = {1, 1};
  const bool predicates = tessera::orient2d(a, b, c) == 1 && tessera::incircle(a, b, c, d) == 0 &&
                          tessera::incircle_sos(a, b, c, d, 0, 1, 2, 3) == -1;
  const std::vector<double> xy = {0, 0, 1, 0, 0, 1, 1, 1};
  const bool sort = tessera::hilbert_order_2d(xy).size() == 4;
  bool range = false;
  try {
    tessera::check_range(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()}, 2);
  } catch (const tessera::InputError&) {
    range = true;
  }
  std::printf("consumer: predicates %s, spatial sort %s, range check %s\n", predicates ? "ok" : "WRONG",
              sort ? "ok" : "WRONG", range ? "ok" : "WRONG");

  // Points on a line, a circle, a plane and a sphere, rounded to doubles: the filters fail on
  // most of them, and the exact stages decide. The inputs use no a * b + c (only sums, or
  // products alone), so that no compiler flag changes them: only the predicates could.
  Stream s;
  Count o2, o3, ic, is;
  for (int k = 0; k < 20000; ++k) {
    const double px = s.next(), py = s.next(), dx = s.next(), dy = s.next();
    const double p[2] = {px, py}, q[2] = {px + dx, py + dy}, r[2] = {q[0] + dx, q[1] + dy};
    o2.add(tessera::orient2d(p, q, r));
    double circle[4][2];
    double sphere[5][3];
    for (int i = 0; i < 5; ++i) {
      const double angle = 6.283185307179586 * s.next(), polar = 3.141592653589793 * s.next();
      if (i < 4) circle[i][0] = std::cos(angle), circle[i][1] = std::sin(angle);
      sphere[i][0] = std::sin(polar) * std::cos(angle);
      sphere[i][1] = std::sin(polar) * std::sin(angle);
      sphere[i][2] = std::cos(polar);
    }
    ic.add(tessera::incircle(circle[0], circle[1], circle[2], circle[3]));
    is.add(tessera::insphere(sphere[0], sphere[1], sphere[2], sphere[3], sphere[4]));
    double plane[4][3];
    for (auto& v : plane) {
      v[0] = s.next(), v[1] = s.next();
      v[2] = v[0] + v[1];
    }
    o3.add(tessera::orient3d(plane[0], plane[1], plane[2], plane[3]));
  }
  std::printf("signs: orient2d %d %d %d, orient3d %d %d %d, incircle %d %d %d, insphere %d %d %d\n", o2.negative,
              o2.zero, o2.positive, o3.negative, o3.zero, o3.positive, ic.negative, ic.zero, ic.positive,
              is.negative, is.zero, is.positive);
  return predicates && sort && range ? 0 : 1;
}
