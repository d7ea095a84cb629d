// Delaunay refinement of a Cdt2 (Ruppert's algorithm with Shewchuk's concentric shells and
// seditious-edge rule; see mesh2.hpp) and conforming Delaunay by subsegment splitting.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "kernel/xorshift.hpp"
#include "kernel.hpp"
#include "tessera/error.hpp"
#include "tessera/mesh2.hpp"

namespace tessera {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// Up to this bound refinement runs in one pass, as tuned on the test inputs (termination is
// proven up to about 20.7 degrees; ordinary inputs reach 34). Above it, a second pass starts
// from the mesh made at this bound (mesh2.hpp).
constexpr double kGuaranteedAngle = 34.0;
// The floor, as a fraction of the local size: of the input's local feature size estimate in
// the first pass (a safeguard far below the edges refinement makes there), of the first
// pass's edge lengths in the second.
constexpr double kFirstPassFloor = 1.0 / 4096;
constexpr double kSecondPassFloor = 0.25;

double sq(double x) { return x * x; }
double dist2(const double* a, const double* b) { return sq(a[0] - b[0]) + sq(a[1] - b[1]); }

std::string format_angle(double degrees) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", degrees);
  return text;
}

// Angles of triangle a, b, c (degrees) at a, b, c.
void angles_of(const double* a, const double* b, const double* c, double* out) {
  const double la = std::sqrt(dist2(b, c)), lb = std::sqrt(dist2(c, a)), lc = std::sqrt(dist2(a, b));
  auto angle = [](double opposite, double s1, double s2) {
    const double cosine = (s1 * s1 + s2 * s2 - opposite * opposite) / (2 * s1 * s2);
    return std::acos(std::clamp(cosine, -1.0, 1.0)) / kDegree;
  };
  out[0] = angle(la, lb, lc);
  out[1] = angle(lb, lc, la);
  out[2] = 180.0 - out[0] - out[1];
}

}  // namespace

struct Cdt2Refiner {
  Cdt2Refiner(Cdt2& target, const MeshOptions& options) : cdt(target), k(target), opt(options) {}

  Cdt2& cdt;
  Cdt2Kernel k;
  const MeshOptions& opt;
  MeshReport report;
  std::uint32_t n0 = 0;      // vertices before refinement: the apexes of concentric shells
  double sin2 = 0.0;         // sin^2 of the angle bound
  double off_constant = 0.0;  // off-center height over the shortest edge, in its lengths
  double floor2 = 0.0;       // squared length below which nothing is split
  // The refinement floor (mesh2.hpp). size[v] is a local length at vertex v, never below
  // g(v) = min over seed vertices u of (seed size(u) + |u - v|), a positive 1-Lipschitz
  // function; no point goes in nearer than floor_factor * size (at its place) to a vertex.
  // Every vertex added is then at least floor_factor * g from the earlier ones, so disks of
  // radius floor_factor * g / 2 (g changes little over them) around them are disjoint, and
  // the number of vertices is bounded by the integral of 1 / (floor_factor * g)^2 over the
  // domain: refinement terminates for every angle bound.
  std::vector<double> size;
  double floor_factor = 0.0;
  bool beyond_guarantee = false;  // the second pass, at a bound above kGuaranteedAngle
  double guard_sin2 = 0.0;        // sin^2 kGuaranteedAngle
  struct Sub {
    std::uint32_t a, b;
  };
  std::vector<Sub> subsegments;
  struct Entry {
    std::uint32_t t, a, b, c;
  };
  // Skinny triangles in buckets by the binary exponent of their shortest edge's square, the
  // shortest first, first in first out within a bucket (Triangle's queue); after them, in
  // one FIFO bucket, those only too large. Against one FIFO queue for all: the small
  // features are resolved before the big triangles around them fill the domain with points
  // that those would make redundant (2 to 5 times fewer triangles at 33 degrees, and the 34
  // degree meshes of the tests terminate); the area-driven sweep keeps its locality and its
  // count (by shortest edge it made 2% more triangles, 20% slower).
  struct Bucket {
    std::vector<Entry> entries;
    std::size_t head = 0;
  };
  static constexpr int kLowestExponent = -1100;  // below ilogb of the smallest subnormal
  std::vector<Bucket> buckets = std::vector<Bucket>(2200);
  std::size_t lowest = buckets.size(), queued = 0;
  // Queues t, bad for reason `why` (badness).
  void push_bad(std::uint32_t t, int why) {
    const std::size_t b = why == 2 ? buckets.size() - 1 : static_cast<std::size_t>(std::ilogb(shortest_edge2(t)) - kLowestExponent);
    buckets[b].entries.push_back({t, k.vertex(t, 0), k.vertex(t, 1), k.vertex(t, 2)});
    lowest = std::min(lowest, b);
    ++queued;
  }
  Entry pop_bad() {
    while (buckets[lowest].head == buckets[lowest].entries.size()) ++lowest;
    Bucket& b = buckets[lowest];
    const Entry e = b.entries[b.head++];
    if (b.head == b.entries.size()) {
      b.entries.clear();
      b.head = 0;
    }
    --queued;
    return e;
  }
  std::vector<std::uint32_t> stamp, cavity;
  std::vector<HalfEdge> encroached;
  std::uint32_t stamp_value = 0;

  const double* P(std::uint32_t v) const { return k.point(v); }

  // The local size at p from the vertices around it, and the nearest of them.
  struct Reach {
    double size = INFINITY, radius = INFINITY;
    std::uint32_t nearest = kNone;
    void add(const double* p, std::uint32_t v, const double* q, double s) {
      const double d = std::sqrt(dist2(p, q));
      this->size = std::min(this->size, s + d);
      if (d < radius) {
        radius = d;
        nearest = v;
      }
    }
    bool below(double factor) const { return radius < factor * this->size; }
  };
  void reach_add(Reach& r, const double* p, std::uint32_t v) const {
    if (v != kInfinite) r.add(p, v, P(v), v < size.size() ? size[v] : INFINITY);
  }
  void set_size(std::uint32_t w, double s) {
    if (size.size() <= w) size.resize(std::size_t{w} + 1, INFINITY);
    size[w] = s;
  }
  bool live(std::uint32_t t) const { return cdt.tds_.tri[3 * std::size_t{t}] != kFree; }
  bool side(std::uint32_t t) const {
    return opt.conforming ? live(t) && !k.is_infinite(t) : cdt.region_[t] >= 0;
  }
  bool budget_left() {
    if (report.steiner_points < opt.max_steiner && cdt.point_count() < Delaunay2::kMaxPoints) return true;
    report.budget_exhausted = true;
    return false;
  }

  // A vertex of an adjacent (domain) triangle strictly inside the diametral circle of h.
  bool encroached_edge(HalfEdge h) const {
    const std::uint32_t a = k.tail(h), b = k.head(h);
    for (const HalfEdge g : {h, k.twin(h)}) {
      const std::uint32_t t = g.cell(), apex = k.vertex(t, g.index());
      if (apex != kInfinite && side(t) && dot_sign2d(P(a), P(b), P(apex)) < 0) return true;
    }
    return false;
  }

  // Calls f(t, index of v in t) for the triangles around v.
  template <class F>
  void around(std::uint32_t v, F&& f) {
    const std::uint32_t first = k.vertex_triangle(v);
    if (first == kNone) return;
    std::uint32_t t = first;
    do {
      const std::uint32_t* c = &cdt.tds_.tri[3 * std::size_t{t}];
      const std::uint32_t i = c[0] == v ? 0 : c[1] == v ? 1 : 2;
      f(t, i);
      t = cdt.tds_.neighbor(t, next3(i));
    } while (t != first);
  }

  void check_around(std::uint32_t v) {
    around(v, [&](std::uint32_t t, std::uint32_t i) {
      for (const std::uint32_t e : {i, prev3(i)}) {  // the edge opposite v, and v -> next
        const HalfEdge h = HalfEdge(t, e);
        if (k.constrained(h) && k.vertex(t, next3(e)) != kInfinite && k.vertex(t, prev3(e)) != kInfinite &&
            encroached_edge(h))
          subsegments.push_back({k.tail(h), k.head(h)});
      }
      if (!opt.conforming && cdt.region_[t] >= 0) queue_if_bad(t);
    });
  }

  double area_limit(std::uint32_t t) const {
    double limit = opt.max_area > 0 ? opt.max_area : std::numeric_limits<double>::infinity();
    const std::int32_t r = cdt.region_[t];
    if (r > 0) {
      const double m = cdt.domain_.regions[static_cast<std::size_t>(r - 1)].max_area;
      if (m > 0) limit = std::min(limit, m);
    }
    if (opt.max_area_at) {
      const double* a = P(k.vertex(t, 0));
      const double* b = P(k.vertex(t, 1));
      const double* c = P(k.vertex(t, 2));
      const double m = opt.max_area_at((a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3);
      if (m > 0) limit = std::min(limit, m);
    }
    return limit;
  }

  // 0: good; 1: an angle below the bound; 2: too large.
  int badness(std::uint32_t t) const {
    const double* a = P(k.vertex(t, 0));
    const double* b = P(k.vertex(t, 1));
    const double* c = P(k.vertex(t, 2));
    const double l[3] = {dist2(b, c), dist2(c, a), dist2(a, b)};
    const double twice_area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (0.5 * twice_area > area_limit(t)) return 2;
    // sin(smallest angle) = 2 A / (product of the two longer edges).
    const int s = l[0] <= l[1] && l[0] <= l[2] ? 0 : l[1] <= l[2] ? 1 : 2;
    if (sq(twice_area) < sin2 * l[(s + 1) % 3] * l[(s + 2) % 3]) return 1;
    return 0;
  }

  double shortest_edge2(std::uint32_t t) const {
    const double* a = P(k.vertex(t, 0));
    const double* b = P(k.vertex(t, 1));
    const double* c = P(k.vertex(t, 2));
    return std::min({dist2(b, c), dist2(c, a), dist2(a, b)});
  }

  void queue_if_bad(std::uint32_t t) {
    if (const int why = badness(t); why != 0) push_bad(t, why);
  }
  // Why a triangle bad by its angle cannot be improved; empty if it can.
  std::string unsplittable(std::uint32_t t) {
    const std::uint32_t v[3] = {k.vertex(t, 0), k.vertex(t, 1), k.vertex(t, 2)};
    double angle[3];
    angles_of(P(v[0]), P(v[1]), P(v[2]), angle);
    const int m = angle[0] <= angle[1] && angle[0] <= angle[2] ? 0 : angle[1] <= angle[2] ? 1 : 2;
    const std::uint32_t apex = v[m], p = v[(m + 1) % 3], q = v[(m + 2) % 3];
    if (dist2(P(p), P(q)) < floor2) return "shortest edge " + std::to_string(p) + "-" + std::to_string(q) + " too short to split";
    // The wedge at the smallest angle between the constrained edges around it.
    std::uint32_t ccw = kNone, cw = kNone, seg_ccw = kNone, seg_cw = kNone;
    {
      // Counter-clockwise from the edge apex -> q (edge of t opposite p).
      std::uint32_t s = t, i = static_cast<std::uint32_t>(m);
      for (std::size_t steps = 0; steps < 100000; ++steps) {
        const HalfEdge h = HalfEdge(s, next3(i));  // prev -> apex side: edge v(i+2) -> v(i)
        if (k.constrained(h)) {
          ccw = k.vertex(s, prev3(i));
          seg_ccw = cdt.constraint_[h.slot()];
          break;
        }
        s = k.twin(h).cell();
        if (s == t) break;
        i = cdt.tds_.tri[3 * std::size_t{s}] == apex ? 0 : cdt.tds_.tri[3 * std::size_t{s} + 1] == apex ? 1 : 2;
      }
      s = t;
      i = static_cast<std::uint32_t>(m);
      for (std::size_t steps = 0; steps < 100000 && ccw != kNone; ++steps) {
        const HalfEdge h = HalfEdge(s, prev3(i));  // apex -> v(i+1)
        if (k.constrained(h)) {
          cw = k.vertex(s, next3(i));
          seg_cw = cdt.constraint_[h.slot()];
          break;
        }
        s = k.twin(h).cell();
        if (s == t) break;
        i = cdt.tds_.tri[3 * std::size_t{s}] == apex ? 0 : cdt.tds_.tri[3 * std::size_t{s} + 1] == apex ? 1 : 2;
      }
    }
    if (ccw != kNone && cw != kNone && ccw != kInfinite && cw != kInfinite) {
      const double* o = P(apex);
      const double a1 = std::atan2(P(cw)[1] - o[1], P(cw)[0] - o[0]);
      const double a2 = std::atan2(P(ccw)[1] - o[1], P(ccw)[0] - o[0]);
      double wedge = (a2 - a1) / kDegree;
      if (wedge < 0) wedge += 360.0;
      if (ccw == cw) wedge = 360.0;  // one segment ends at the apex: both walks met it
      if (wedge < opt.min_angle * 1.0001)
        return "angle " + format_angle(wedge) + " deg between input segments " + segment_name(seg_cw) + " and " +
               segment_name(seg_ccw) + " at vertex " + std::to_string(apex);
    }
    // Seditious edge: p and q on two segments sharing an endpoint, equally far from it.
    const std::uint32_t sp = cdt.vertex_segment_[p], sq_ = cdt.vertex_segment_[q];
    if (p >= n0 && q >= n0 && sp < cdt.segment_count() && sq_ < cdt.segment_count() && sp != sq_) {
      const auto seg = cdt.segments_;
      const auto voi = cdt.vertex_of_input_;
      const std::uint32_t e1[2] = {voi[seg[2 * sp]], voi[seg[2 * sp + 1]]};
      const std::uint32_t e2[2] = {voi[seg[2 * sq_]], voi[seg[2 * sq_ + 1]]};
      for (const std::uint32_t o : e1)
        if (o == e2[0] || o == e2[1]) {
          const double d1 = dist2(P(o), P(p)), d2 = dist2(P(o), P(q));
          if (d1 < 1.002 * d2 && d2 < 1.002 * d1) {
            double wedge = std::abs(std::atan2(P(p)[1] - P(o)[1], P(p)[0] - P(o)[0]) -
                                    std::atan2(P(q)[1] - P(o)[1], P(q)[0] - P(o)[0])) / kDegree;
            if (wedge > 180) wedge = 360 - wedge;
            return "seditious edge " + std::to_string(p) + "-" + std::to_string(q) + " between input segments " +
                   std::to_string(sp) + " and " + std::to_string(sq_) + " meeting at " + format_angle(wedge) +
                   " deg at vertex " + std::to_string(o);
          }
        }
    }
    return {};
  }

  static std::string segment_name(std::uint32_t id) {
    return id == Cdt2::kHullSegment ? std::string("(hull)") : std::to_string(id);
  }

  // Where subsegment s is split (concentric shells or midpoint).
  void split_point(const Sub& s, double* p) const {
    const double* a = P(s.a);
    const double* b = P(s.b);
    const bool apex_a = s.a < n0, apex_b = s.b < n0;
    if (apex_a != apex_b) {
      // Concentric shells: a power-of-two distance from the old vertex.
      const double* o = apex_a ? a : b;
      const double* x = apex_a ? b : a;
      const double length = std::sqrt(dist2(o, x));
      const double d = std::exp2(std::round(std::log2(0.5 * length)));
      const double f = d / length;
      p[0] = o[0] + f * (x[0] - o[0]);
      p[1] = o[1] + f * (x[1] - o[1]);
    } else {
      p[0] = 0.5 * (a[0] + b[0]);
      p[1] = 0.5 * (a[1] + b[1]);
    }
  }
  // Second pass: whether triangle a, b, c would have an angle below kGuaranteedAngle (the
  // first pass's bound). A point that would make one is not inserted, so the second pass
  // never leaves a smaller angle than the first (Delaunay flips after a split only raise the
  // smallest angle, so checking the triangles before them is enough).
  bool worse(const double* a, const double* b, const double* c) const {
    const double l[3] = {dist2(b, c), dist2(c, a), dist2(a, b)};
    const double twice_area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    const int s = l[0] <= l[1] && l[0] <= l[2] ? 0 : l[1] <= l[2] ? 1 : 2;
    return sq(twice_area) < guard_sin2 * l[(s + 1) % 3] * l[(s + 2) % 3];
  }
  bool split_worsens(const Sub& s, const double* p) const {
    if (!beyond_guarantee) return false;
    const HalfEdge h = k.find_edge(s.a, s.b);
    if (!h.valid()) return false;
    for (const HalfEdge g : {h, k.twin(h)}) {
      const std::uint32_t t = g.cell(), apex = k.vertex(t, g.index());
      if (apex == kInfinite || !side(t)) continue;
      const double* o = P(apex);
      const double* x = P(k.tail(g));
      const double* y = P(k.head(g));
      if (worse(x, p, o) || worse(p, y, o)) return true;
    }
    return false;
  }
  bool cavity_worsens(const double* center) const {
    if (!beyond_guarantee) return false;
    for (const std::uint32_t s : cavity)
      for (std::uint32_t i = 0; i < 3; ++i) {
        const HalfEdge h = HalfEdge(s, i);
        const std::uint32_t u = k.twin(h).cell();
        if (!k.constrained(h) && stamp[u] == stamp_value) continue;  // inside the cavity
        if (cdt.region_[s] >= 0 && worse(P(k.tail(h)), P(k.head(h)), center)) return true;
      }
    return false;
  }

  // The split point's reach: its endpoints and the apexes beside it (the vertices that can
  // be nearest to a point on a CDT edge).
  Reach split_reach(const Sub& s, const double* p) const {
    Reach r;
    reach_add(r, p, s.a);
    reach_add(r, p, s.b);
    const HalfEdge h = k.find_edge(s.a, s.b);
    if (h.valid())
      for (const HalfEdge g : {h, k.twin(h)}) reach_add(r, p, k.vertex(g.cell(), g.index()));
    return r;
  }
  bool below_floor(const Sub& s) const {
    if (floor_factor == 0.0) return false;
    double p[2];
    split_point(s, p);
    return split_reach(s, p).below(floor_factor) || split_worsens(s, p);
  }

  bool splittable(const Sub& s) const {
    if (dist2(P(s.a), P(s.b)) < floor2) return false;
    if (below_floor(s)) return false;
    return std::find(refused.begin(), refused.end(), std::pair{std::min(s.a, s.b), std::max(s.a, s.b)}) == refused.end();
  }
  // Subsegments whose split point neither triangle beside them could take, a few ulps either
  // way (both of them slivers); never tried again.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> refused;

  void split(const Sub& s) {
    const HalfEdge h = k.find_edge(s.a, s.b);
    if (!h.valid() || !k.constrained(h) || !may_split(h) || !splittable(s)) return;
    // Copies: adding the split point may move the point array.
    const double a[2] = {P(s.a)[0], P(s.a)[1]}, b[2] = {P(s.b)[0], P(s.b)[1]};
    double p[2];
    split_point(s, p);
    const double local_size = split_reach(s, p).size;
    const std::size_t before = cdt.point_count();
    const std::uint32_t w = (p[0] == a[0] && p[1] == a[1]) || (p[0] == b[0] && p[1] == b[1]) ? kNone : k.add_point(p);
    // The rounded point is off the line by up to an ulp, and a sliver beside the subsegment
    // (left by earlier rounded splits, outside the domain against a bent boundary) may be
    // too thin to take it. Then the point goes strictly inside a triangle beside the
    // subsegment, stepped one ulp at a time towards the domain side first, and the constraint
    // is re-routed through it (split_constrained_off).
    const double nx = -(b[1] - a[1]), ny = b[0] - a[0];  // towards the triangle left of h
    const int prefer = cdt.region_[h.cell()] >= 0 ? 1 : -1;
    bool done = false;
    for (int attempt = 0; w != kNone && !done && attempt <= 8; ++attempt) {
      const int steps = (attempt + 1) / 2, direction = attempt % 2 == 1 ? prefer : -prefer;
      double q[2] = {p[0], p[1]};
      for (int j = 0; j < steps; ++j) {
        if (nx != 0) q[0] = std::nextafter(q[0], direction * nx > 0 ? INFINITY : -INFINITY);
        if (ny != 0) q[1] = std::nextafter(q[1], direction * ny > 0 ? INFINITY : -INFINITY);
      }
      cdt.points_[2 * std::size_t{w}] = q[0];
      cdt.points_[2 * std::size_t{w} + 1] = q[1];
      done = k.split_edge(h, w) || k.split_constrained_off(h, w);
    }
    if (!done) {
      if (w != kNone) k.drop_last_point();
      refused.emplace_back(std::min(s.a, s.b), std::max(s.a, s.b));
      return;
    }
    k.legalize();
    ++report.segment_splits;
    report.steiner_points += cdt.point_count() - before;
    set_size(w, local_size);
    check_around(w);
  }

  // The triangle holding c, walking from t without crossing a constrained edge; kNone and
  // the blocking half-edge when one is in the way.
  std::uint32_t walk_to(std::uint32_t t, const double* c, HalfEdge& blocked) {
    std::uint32_t previous = kNone;
    for (std::size_t steps = 0; steps < 1000000; ++steps) {
      HalfEdge exit, wall;
      const std::uint32_t first = static_cast<std::uint32_t>(detail::xorshift(k.walk_random_) % 3);
      for (std::uint32_t j = 0; j < 3; ++j) {
        const std::uint32_t i = (first + j) % 3;
        const HalfEdge h = HalfEdge(t, i);
        if ((k.twin(h).cell()) == previous) continue;
        if (orient2d(P(k.tail(h)), P(k.head(h)), c) >= 0) continue;
        if (k.constrained(h)) wall = h;
        else {
          exit = h;
          break;
        }
      }
      if (!exit.valid()) {
        blocked = wall;
        return wall.valid() ? kNone : t;
      }
      previous = t;
      t = k.twin(exit).cell();
    }
    blocked = {};
    return kNone;
  }

  // Whether refinement may split constrained edge h (MeshOptions::segment_splits).
  bool may_split(HalfEdge h) const {
    if (opt.segment_splits == MeshOptions::SegmentSplits::all) return true;
    if (opt.segment_splits == MeshOptions::SegmentSplits::none) return false;
    return (cdt.region_[h.cell()] >= 0) == (cdt.region_[k.twin(h).cell()] >= 0);
  }

  // The point that improves bad triangle t (why: badness); false if it cannot be computed.
  bool insertion_point(std::uint32_t t, int why, double* center) const {
    const double* a = P(k.vertex(t, 0));
    const double* b = P(k.vertex(t, 1));
    const double* cc = P(k.vertex(t, 2));
    const double bx = b[0] - a[0], by = b[1] - a[1], cx = cc[0] - a[0], cy = cc[1] - a[1];
    const double d = 2 * (bx * cy - by * cx);
    const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    center[0] = a[0] + (cy * b2 - by * c2) / d;
    center[1] = a[1] + (bx * c2 - cx * b2) / d;
    // Skinny triangles take Üngör's off-center instead when it is nearer their shortest edge:
    // the point on that edge's bisector that makes a triangle just meeting the bound with it
    // (Triangle's constant 0.475 cot(angle / 2)). Fewer points than circumcenters: 9181
    // instead of 22625 triangles for the square with a circular hole at 33 degrees.
    if (why == 1) {
      const std::uint32_t v[3] = {k.vertex(t, 0), k.vertex(t, 1), k.vertex(t, 2)};
      const double l[3] = {dist2(P(v[1]), P(v[2])), dist2(P(v[2]), P(v[0])), dist2(P(v[0]), P(v[1]))};
      const int s = l[0] <= l[1] && l[0] <= l[2] ? 0 : l[1] <= l[2] ? 1 : 2;
      const double* p = P(v[(s + 1) % 3]);
      const double* q = P(v[(s + 2) % 3]);
      const double m[2] = {0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])};
      const double off[2] = {m[0] - off_constant * (q[1] - p[1]), m[1] + off_constant * (q[0] - p[0])};
      if (dist2(off, m) < dist2(center, m)) {
        center[0] = off[0];
        center[1] = off[1];
      }
    }
    return std::isfinite(center[0]) && std::isfinite(center[1]) && cdt.in_range(center[0], center[1]);
  }

  // For a triangle left bad: the subsegment that may not be split between it and its
  // insertion point, if that is why.
  std::string beyond_kept_subsegment(std::uint32_t t, int why) {
    double center[2];
    HalfEdge blocked;
    if (!insertion_point(t, why, center) || walk_to(t, center, blocked) != kNone || !blocked.valid() || may_split(blocked))
      return {};
    return "its circumcenter lies beyond subsegment " + std::to_string(k.tail(blocked)) + "-" +
           std::to_string(k.head(blocked)) + " of segment " + segment_name(cdt.constraint_[blocked.slot()]) +
           ", which may not be split (no Steiner points on " +
           (opt.segment_splits == MeshOptions::SegmentSplits::none ? "segments)" : "the boundary)");
  }

  // The triangle holding center (kNone if a constrained edge is in the way), and, in
  // `encroached`, the subsegments it encroaches (or the one in the way); in `cavity`, the
  // triangles it would replace.
  std::uint32_t locate_candidate(std::uint32_t t, const double* center) {
    HalfEdge blocked;
    const std::uint32_t at = walk_to(t, center, blocked);
    encroached.clear();
    cavity.clear();
    if (at == kNone) {
      if (blocked.valid()) encroached.push_back(blocked);
    } else {
      // The cavity the circumcenter would open; subsegments on its boundary that it encroaches.
      if (++stamp_value == 0) {
        std::fill(stamp.begin(), stamp.end(), 0);
        stamp_value = 1;
      }
      stamp.resize(cdt.region_.size(), 0);
      cavity.assign({at});
      stamp[at] = stamp_value;
      for (std::size_t q = 0; q < cavity.size(); ++q) {
        const std::uint32_t s = cavity[q];
        for (std::uint32_t i = 0; i < 3; ++i) {
          const HalfEdge h = HalfEdge(s, i);
          if (k.constrained(h)) {
            if (dot_sign2d(P(k.tail(h)), P(k.head(h)), center) < 0) encroached.push_back(h);
            continue;
          }
          const std::uint32_t u = k.twin(h).cell();
          if (stamp[u] == stamp_value || k.is_infinite(u)) continue;
          if (incircle_sos(P(k.vertex(u, 0)), P(k.vertex(u, 1)), P(k.vertex(u, 2)), center) > 0) {
            stamp[u] = stamp_value;
            cavity.push_back(u);
          }
        }
      }
    }
    return at;
  }

  // The candidate's reach over the cavity's vertices (its nearest visible vertices).
  Reach candidate_reach(const double* center) const {
    Reach r;
    for (const std::uint32_t s : cavity)
      for (std::uint32_t i = 0; i < 3; ++i) reach_add(r, center, k.vertex(s, i));
    return r;
  }

  // For a triangle left bad: its insertion point, or the split point of a subsegment it
  // encroaches, lies below the refinement floor, if that is why.
  std::string below_floor_reason(std::uint32_t t, int why) {
    double center[2];
    if (floor_factor == 0.0 || why != 1 || !insertion_point(t, why, center)) return {};
    const std::uint32_t at = locate_candidate(t, center);
    const std::string beyond = beyond_guarantee ? " (the angle bound " + format_angle(opt.min_angle) +
                                                      " deg is beyond what refinement can guarantee, " +
                                                      format_angle(kGuaranteedAngle) + ")"
                                                : " (a feature of the input far smaller than the mesh around it)";
    auto describe = [&](const Reach& r) {
      char text[96];
      std::snprintf(text, sizeof text, "%.3g from vertex %u, below the refinement floor %.3g", r.radius, r.nearest,
                    floor_factor * r.size);
      return std::string(text);
    };
    if (at != kNone) {
      const Reach r = candidate_reach(center);
      if (r.below(floor_factor)) return "its circumcenter would lie " + describe(r) + beyond;
      if (cavity_worsens(center))
        return "its circumcenter would make a triangle with an angle below " + format_angle(kGuaranteedAngle) +
               " deg" + beyond;
    }
    for (const HalfEdge h : encroached) {
      const Sub s{k.tail(h), k.head(h)};
      if (!may_split(h) || !below_floor(s)) continue;
      double p[2];
      split_point(s, p);
      const Reach r = split_reach(s, p);
      return "its circumcenter encroaches subsegment " + std::to_string(s.a) + "-" + std::to_string(s.b) +
             ", whose split point would " +
             (r.below(floor_factor) ? "lie " + describe(r)
                                    : "make a triangle with an angle below " + format_angle(kGuaranteedAngle) + " deg") +
             beyond;
    }
    return {};
  }

  void process(const Entry& e) {
    const std::uint32_t t = e.t;
    if (!live(t) || k.vertex(t, 0) != e.a || k.vertex(t, 1) != e.b || k.vertex(t, 2) != e.c || cdt.region_[t] < 0)
      return;
    const int why = badness(t);
    if (why == 0) return;
    if (why == 1 && !unsplittable(t).empty()) return;
    double center[2];
    if (!insertion_point(t, why, center)) return;
    const std::uint32_t at = locate_candidate(t, center);
    Reach reach;
    if (at != kNone) {
      reach = candidate_reach(center);
      // Area-driven points are exempt: a triangle larger than A has a circumradius of at
      // least 0.877 sqrt(A), which bounds them below by itself; their size is their radius.
      if (why == 1 && (reach.below(floor_factor) || cavity_worsens(center))) {
        ++report.below_floor;
        return;
      }
    }
    bool any = false, stuck = at == kNone;
    for (const HalfEdge h : encroached) {
      if (!may_split(h)) continue;  // encroached it stays: the point goes in anyway (if it can)
      const Sub s{k.tail(h), k.head(h)};
      if (splittable(s)) {
        subsegments.push_back(s);
        any = true;
      } else {
        stuck = true;
      }
    }
    if (any || stuck) {
      ++report.rejected_circumcenters;
      if (any) push_bad(t, why);  // retried once the subsegments are split
      return;
    }
    for (std::uint32_t i = 0; i < 3; ++i) {  // exactly on a subsegment that may not be split
      const HalfEdge h = HalfEdge(at, i);
      if (k.constrained(h) && !may_split(h) && orient2d(P(k.tail(h)), P(k.head(h)), center) == 0) {
        ++report.rejected_circumcenters;
        return;
      }
    }
    const std::size_t before = cdt.point_count();
    const std::uint32_t w = k.insert_in(k.add_point(center), at);
    if (cdt.point_count() == before) return;  // the center rounded onto a vertex
    ++report.circumcenters;
    ++report.steiner_points;
    set_size(w, why == 2 ? std::min(reach.size, reach.radius) : reach.size);
    check_around(w);
  }

  void set_bound(double degrees) {
    sin2 = sq(std::sin(degrees * kDegree));
    if (degrees > 0) off_constant = 0.475 / std::tan(0.5 * degrees * kDegree);
  }

  // Sizes at the vertices there are: the shortest edge at each and, for the input, also the
  // smallest altitude of a triangle around it (a vertex near a segment it is not joined to,
  // the other kind of local feature).
  void seed_sizes(bool altitudes) {
    size.assign(cdt.point_count(), INFINITY);
    for (std::size_t t = 0; t < cdt.region_.size(); ++t) {
      if (!live(static_cast<std::uint32_t>(t)) || k.is_infinite(static_cast<std::uint32_t>(t))) continue;
      const std::uint32_t v[3] = {k.vertex(static_cast<std::uint32_t>(t), 0), k.vertex(static_cast<std::uint32_t>(t), 1),
                                  k.vertex(static_cast<std::uint32_t>(t), 2)};
      const double* a = P(v[0]);
      const double* b = P(v[1]);
      const double* c = P(v[2]);
      const double l[3] = {std::sqrt(dist2(b, c)), std::sqrt(dist2(c, a)), std::sqrt(dist2(a, b))};
      const double twice_area = std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
      for (int i = 0; i < 3; ++i) {
        double s = std::min(l[(i + 1) % 3], l[(i + 2) % 3]);
        if (altitudes && l[i] > 0) s = std::min(s, twice_area / l[i]);
        size[v[i]] = std::min(size[v[i]], s);
      }
    }
  }

  void drain() {
    while (budget_left()) {
      if (!subsegments.empty()) {
        const Sub s = subsegments.back();
        subsegments.pop_back();
        split(s);
      } else if (queued != 0) {
        process(pop_bad());
      } else {
        break;
      }
    }
  }

  void run() {
    if (!(opt.min_angle >= 0.0 && opt.min_angle <= 60.0))
      throw InputError("minimum angle must be in [0, 60] degrees, got " + format_angle(opt.min_angle));
    if (std::isnan(opt.max_area)) throw InputError("maximum area is not a number");
    if (cdt.dimension() < 2) return;
    n0 = static_cast<std::uint32_t>(cdt.point_count());
    set_bound(std::min(opt.min_angle, kGuaranteedAngle));
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (std::size_t v = 0; v < cdt.point_count(); ++v)
      for (int j = 0; j < 2; ++j) {
        lo[j] = std::min(lo[j], cdt.points_[2 * v + j]);
        hi[j] = std::max(hi[j], cdt.points_[2 * v + j]);
      }
    // Below 2^-40 of the extent a split point is barely representable: nothing shorter is split.
    floor2 = (sq(hi[0] - lo[0]) + sq(hi[1] - lo[1])) * 0x1p-80;
    const std::size_t slots = cdt.region_.size();
    // Hull edges bounding the domain become boundaries: refinement never leaves the hull.
    if (!opt.conforming)
      for (std::size_t t = 0; t < slots; ++t) {
        if (!live(static_cast<std::uint32_t>(t)) || !k.is_infinite(static_cast<std::uint32_t>(t))) continue;
        const std::uint32_t i = k.vertex(static_cast<std::uint32_t>(t), 0) == kInfinite ? 0
                                : k.vertex(static_cast<std::uint32_t>(t), 1) == kInfinite ? 1 : 2;
        const HalfEdge h = HalfEdge(static_cast<std::uint32_t>(t), i);
        if (!k.constrained(h) && cdt.region_[k.twin(h).cell()] >= 0) k.set_constraint(h, Cdt2::kHullSegment);
      }
    for (std::size_t t = 0; t < slots; ++t) {
      if (!live(static_cast<std::uint32_t>(t)) || k.is_infinite(static_cast<std::uint32_t>(t))) continue;
      for (std::uint32_t i = 0; i < 3; ++i) {
        const HalfEdge h = HalfEdge(static_cast<std::uint32_t>(t), i);
        if (k.constrained(h) && (k.tail(h) < k.head(h) || k.is_infinite(k.twin(h).cell())) && encroached_edge(h))
          subsegments.push_back({k.tail(h), k.head(h)});
      }
      if (!opt.conforming && cdt.region_[t] >= 0) queue_if_bad(static_cast<std::uint32_t>(t));
    }
    if (!opt.conforming) seed_sizes(true);
    floor_factor = opt.conforming ? 0.0 : kFirstPassFloor;
    drain();
    if (!opt.conforming && opt.min_angle > kGuaranteedAngle && !report.budget_exhausted) {
      // Second pass: the first pass's mesh is graded to the input's features; its edge
      // lengths are the size field now, and the floor a quarter of them, so the pass adds at
      // most a constant times as many vertices as the first made (the packing bound above).
      beyond_guarantee = true;
      guard_sin2 = sq(std::sin(kGuaranteedAngle * kDegree));
      set_bound(opt.min_angle);
      seed_sizes(false);
      floor_factor = kSecondPassFloor;
      for (std::size_t t = 0; t < cdt.region_.size(); ++t)
        if (live(static_cast<std::uint32_t>(t)) && !k.is_infinite(static_cast<std::uint32_t>(t)) &&
            cdt.region_[t] >= 0)
          queue_if_bad(static_cast<std::uint32_t>(t));
      drain();
    }
    // What is left.
    for (std::size_t t = 0; t < cdt.region_.size(); ++t) {
      if (!live(static_cast<std::uint32_t>(t)) || k.is_infinite(static_cast<std::uint32_t>(t))) continue;
      if (opt.conforming) {
        for (std::uint32_t i = 0; i < 3; ++i) {
          const HalfEdge h = HalfEdge(static_cast<std::uint32_t>(t), i);
          if (k.constrained(h) && (k.tail(h) < k.head(h) || k.is_infinite(k.twin(h).cell())) && encroached_edge(h))
            ++report.unsplit_subsegments;
        }
        continue;
      }
      if (cdt.region_[t] < 0) continue;
      const int why = badness(static_cast<std::uint32_t>(t));
      if (why == 0) continue;
      ++report.remaining_count;
      if (report.remaining.size() >= 1000) continue;
      BadTriangle b;
      double angle[3];
      for (std::uint32_t i = 0; i < 3; ++i) b.vertices[i] = k.vertex(static_cast<std::uint32_t>(t), i);
      angles_of(P(b.vertices[0]), P(b.vertices[1]), P(b.vertices[2]), angle);
      b.min_angle = std::min({angle[0], angle[1], angle[2]});
      const double* a = P(b.vertices[0]);
      const double* c1 = P(b.vertices[1]);
      const double* c2 = P(b.vertices[2]);
      b.area = 0.5 * ((c1[0] - a[0]) * (c2[1] - a[1]) - (c1[1] - a[1]) * (c2[0] - a[0]));
      if (why == 1) b.reason = unsplittable(static_cast<std::uint32_t>(t));
      if (b.reason.empty()) b.reason = beyond_kept_subsegment(static_cast<std::uint32_t>(t), why);
      if (b.reason.empty() && !report.budget_exhausted) b.reason = below_floor_reason(static_cast<std::uint32_t>(t), why);
      if (b.reason.empty())
        b.reason = report.budget_exhausted ? "Steiner point budget exhausted"
                   : why == 2               ? "area above the limit: the split points are too close to vertices"
                                            : "its circumcenter encroaches subsegments too short to split";
      report.remaining.push_back(std::move(b));
    }
    report.quality = mesh_quality(cdt);
  }
};

MeshReport refine(Cdt2& cdt, const MeshOptions& options) {
  Cdt2Refiner refiner(cdt, options);
  refiner.run();
  return std::move(refiner.report);
}

MeshQuality mesh_quality(const Cdt2& cdt) {
  MeshQuality q;
  q.angle_histogram.assign(18, 0);
  q.radius_edge_histogram.assign(std::size(MeshQuality::kRadiusEdgeBins) + 1, 0);
  const auto t = cdt.triangles();
  const auto pts = cdt.points();
  q.triangles = t.size() / 3;
  q.min_angle = q.triangles ? 180.0 : 0.0;
  for (std::size_t k = 0; k < t.size(); k += 3) {
    const double* a = &pts[2 * std::size_t{t[k]}];
    const double* b = &pts[2 * std::size_t{t[k + 1]}];
    const double* c = &pts[2 * std::size_t{t[k + 2]}];
    double angle[3];
    angles_of(a, b, c, angle);
    for (const double x : angle) {
      q.angle_histogram[std::min<std::size_t>(17, static_cast<std::size_t>(std::max(0.0, x) / 10.0))]++;
      q.min_angle = std::min(q.min_angle, x);
      q.max_angle = std::max(q.max_angle, x);
    }
    const double area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    q.area += area;
    const double la = dist2(b, c), lb = dist2(c, a), lc = dist2(a, b);
    // R = la lb lc / (4 A); ratio R / shortest.
    const double ratio = std::sqrt(la * lb * lc) / (4 * area) / std::sqrt(std::min({la, lb, lc}));
    q.max_radius_edge = std::max(q.max_radius_edge, ratio);
    std::size_t bin = 0;
    while (bin < std::size(MeshQuality::kRadiusEdgeBins) && ratio >= MeshQuality::kRadiusEdgeBins[bin]) ++bin;
    q.radius_edge_histogram[bin]++;
  }
  return q;
}

}  // namespace tessera
