// Sutherland-Hodgman clipping of a labelled polygon by one half-plane, written so that two
// cells sharing an edge cut it identically.
//
// Why the cells stay a partition: the edge between two cells is stored in both with the
// same two doubles as endpoints; the side of each endpoint is decided by a function of that
// point alone, and the intersection of an edge with the clip line by a function of the
// unordered pair of endpoints. So the piece of a shared edge that survives is the same in
// both cells, and the pieces cancel in the sum of their signed areas. Sutherland-Hodgman
// keeps the winding number of its input inside the half-plane even for a polygon that is
// not convex or not simple (what it cuts away are loops outside), so the clipped cells of
// any polygons whose edges cancel in pairs still add up to the clip region.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tessera/predicates.hpp"

namespace tessera::detail {

// A polygon vertex with the label of the edge that leaves it: the neighbouring site across
// that edge, or one of the two markers below.
struct CellVertex {
  double p[2];
  std::uint32_t label;
};

inline constexpr std::uint32_t kBoundaryEdge = 0xFFFFFFFFu;  // along the clip region's boundary
inline constexpr std::uint32_t kFarEdge = 0xFFFFFFFEu;       // the far closure of an unbounded cell

// Lexicographic order, the tie-break that makes an intersection symmetric in its endpoints.
inline bool lexicographically_less(const double* a, const double* b) noexcept {
  return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
}

// A cyclic sequence of labelled vertices that never holds two equal consecutive vertices:
// pushing a copy of the last vertex replaces its label (the zero-length edge disappears and
// the vertex leaves along the new edge).
class CellPolygon {
public:
  void clear() noexcept { v_.clear(); }
  std::size_t size() const noexcept { return v_.size(); }
  const CellVertex& operator[](std::size_t k) const noexcept { return v_[k]; }
  const CellVertex* begin() const noexcept { return v_.data(); }
  const CellVertex* end() const noexcept { return v_.data() + v_.size(); }
  void assign(const CellVertex* first, const CellVertex* last) { v_.assign(first, last); }
  void push(const double* p, std::uint32_t label) {
    if (!v_.empty() && v_.back().p[0] == p[0] && v_.back().p[1] == p[1]) {
      v_.back().label = label;
      return;
    }
    v_.push_back({{p[0], p[1]}, label});
  }
  // Removes a last vertex equal to the first (the edge between them has length zero).
  void close() noexcept {
    while (v_.size() > 1 && v_.back().p[0] == v_.front().p[0] && v_.back().p[1] == v_.front().p[1])
      v_.pop_back();
  }
  void swap(CellPolygon& other) noexcept { v_.swap(other.v_); }

private:
  std::vector<CellVertex> v_;
};

// The half-plane of an axis-parallel side of a box: coordinate `axis` >= bound (keep_above)
// or <= bound. Exact side tests, and intersections exactly on the line.
struct BoxSide {
  int axis;
  double bound;
  bool keep_above;

  int side(const double* p) const noexcept {
    const double v = p[axis];
    return keep_above ? (v > bound) - (v < bound) : (v < bound) - (v > bound);
  }
  void intersect(const double* p, const double* q, double* out) const noexcept {
    // From the endpoint nearer to the line: the error scales with the distance travelled.
    const double dp = std::abs(p[axis] - bound), dq = std::abs(q[axis] - bound);
    const bool from_p = dp < dq || (dp == dq && lexicographically_less(p, q));
    const double* base = from_p ? p : q;
    const double* other = from_p ? q : p;
    const int o = 1 - axis;
    const double t = (bound - base[axis]) / (other[axis] - base[axis]);
    double w = base[o] + t * (other[o] - base[o]);
    w = std::clamp(w, std::min(base[o], other[o]), std::max(base[o], other[o]));
    out[axis] = bound;
    out[o] = w;
  }
};

// The half-plane on the left of the line a -> b (an edge of a counter-clockwise convex
// polygon). Exact side tests by orient2d. The intersection only needs the ratio of two
// offsets from the line, computed in units of 1 / unit (a power of two near the region's
// size) so that the products neither underflow at 1e-200 nor overflow at 1e200.
struct LineSide {
  const double* a;
  const double* b;
  double unit;

  int side(const double* p) const noexcept { return orient2d(a, b, p); }
  double offset(const double* p) const noexcept {
    return ((b[0] - a[0]) * unit) * ((p[1] - a[1]) * unit) -
           ((b[1] - a[1]) * unit) * ((p[0] - a[0]) * unit);
  }
  void intersect(const double* p, const double* q, double* out) const noexcept {
    const double fp = offset(p), fq = offset(q);
    const bool from_p =
        std::abs(fp) < std::abs(fq) || (std::abs(fp) == std::abs(fq) && lexicographically_less(p, q));
    const double* base = from_p ? p : q;
    const double* other = from_p ? q : p;
    const double fb = from_p ? fp : fq, fo = from_p ? fq : fp;
    double t = fb / (fb - fo);
    if (!(t >= 0.0)) t = 0.0;  // also NaN: the exact signs differ but the doubles did not
    if (t > 1.0) t = 1.0;
    out[0] = base[0] + t * (other[0] - base[0]);
    out[1] = base[1] + t * (other[1] - base[1]);
  }
};

// out = in cut by the half-plane; `sides` is scratch. Returns false, leaving `out`
// untouched, when no vertex is strictly outside (the polygon is unchanged).
template <class Side>
bool clip_half_plane(const CellPolygon& in, const Side& half_plane, CellPolygon& out,
                     std::vector<signed char>& sides) {
  const std::size_t m = in.size();
  sides.resize(m);
  bool any_outside = false;
  for (std::size_t k = 0; k < m; ++k) {
    sides[k] = static_cast<signed char>(half_plane.side(in[k].p));
    any_outside |= sides[k] < 0;
  }
  if (!any_outside) return false;
  out.clear();
  double x[2];
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t l = k + 1 == m ? 0 : k + 1;
    const CellVertex& p = in[k];
    const CellVertex& q = in[l];
    const int sp = sides[k], sq = sides[l];
    if (sp >= 0) {
      if (sq >= 0) {
        out.push(p.p, p.label);
      } else if (sp > 0) {  // leaves: along the clip line from the exit point
        out.push(p.p, p.label);
        half_plane.intersect(p.p, q.p, x);
        out.push(x, kBoundaryEdge);
      } else {  // on the line, then outside
        out.push(p.p, kBoundaryEdge);
      }
    } else if (sq > 0) {  // enters: the rest of this edge is kept
      half_plane.intersect(p.p, q.p, x);
      out.push(x, p.label);
    }
  }
  out.close();
  return true;
}

}  // namespace tessera::detail
