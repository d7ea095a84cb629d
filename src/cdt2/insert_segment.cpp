// Exact segment insertion into a CDT (Anglada's algorithm, as in seed 002): walk from a
// towards b with orient2d, collect the triangles the segment crosses, remove them, and
// retriangulate the two pseudo-polygons on either side by the constrained Delaunay
// criterion. The walk stops early at a vertex exactly on the segment (the segment is split
// there) and at a constrained edge it crosses (both are split at their intersection).
#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "kernel.hpp"
#include "tessera/error.hpp"

namespace tessera {
namespace {

// The intersection of segments ab and xy (crossing properly), in double, relative to a.
void intersection(const double* a, const double* b, const double* x, const double* y, double* out) {
  const double bx = b[0] - a[0], by = b[1] - a[1];
  const double d1 = bx * (x[1] - a[1]) - by * (x[0] - a[0]);
  const double d2 = bx * (y[1] - a[1]) - by * (y[0] - a[0]);
  double s = d1 == d2 ? 0.5 : d1 / (d1 - d2);
  s = std::clamp(s, 0.0, 1.0);
  out[0] = x[0] + s * (y[0] - x[0]);
  out[1] = x[1] + s * (y[1] - x[1]);
}

}  // namespace

void Cdt2Kernel::insert_segment(std::uint32_t a0, std::uint32_t b0, std::uint32_t id) {
  const std::size_t base = pieces_.size();
  pieces_.push_back({a0, b0, id});
  while (pieces_.size() > base) {
    const Piece piece = pieces_.back();
    pieces_.pop_back();
    const std::uint32_t a = piece.a, b = piece.b;
    if (a == b) continue;
    const double* pa = point(a);
    const double* pb = point(b);

    // Around a: the edge to b, an edge along the segment, or the triangle it leaves a through.
    std::uint32_t t = c.vertex_tri_[a];
    HalfEdge start_edge;
    const std::uint32_t first = t;
    bool done = false;
    do {
      const std::uint32_t* v = &c.tds_.tri[3 * std::size_t{t}];
      const std::uint32_t k = v[0] == a ? 0 : v[1] == a ? 1 : 2;
      const std::uint32_t x = v[next3(k)], y = v[prev3(k)];
      if (x != kInfinite) {
        const int ox = x == b ? 0 : orient2d(pa, pb, point(x));
        if (ox == 0 && (x == b || dot_sign2d(pa, point(x), pa, pb) > 0)) {
          // Edge a -> x lies along the segment: constrain it and go on from x.
          const HalfEdge h = HalfEdge(t, prev3(k));
          const std::uint32_t old = c.constraint_[h.slot()];
          if (old == kNone) set_constraint(h, piece.id);
          else if (old != piece.id) merged_onto_ = old;
          if (old == kNone) ++fresh_pieces_;
          if (x != b) pieces_.push_back({x, b, piece.id});
          done = true;
          break;
        }
        if (y != kInfinite && ox < 0 && orient2d(pa, pb, point(y)) > 0) {
          start_edge = HalfEdge(t, k);
          break;
        }
      }
      t = c.tds_.neighbor(t, next3(k));
    } while (t != first);
    if (done) continue;
    if (!start_edge.valid()) throw std::logic_error("Cdt2: no triangle at a segment's start");

    // Walk across the edges the segment crosses.
    crossed_.clear();
    left_.assign({a});
    right_.assign({a});
    left_out_.clear();
    right_out_.clear();
    {
      const std::uint32_t k = start_edge.index();
      left_.push_back(vertex(t, prev3(k)));
      right_.push_back(vertex(t, next3(k)));
      left_out_.push_back(twin(HalfEdge(t, next3(k))));   // inside: y -> a
      right_out_.push_back(twin(HalfEdge(t, prev3(k))));  // inside: a -> x
      crossed_.push_back(t);
    }
    HalfEdge h = start_edge;
    std::uint32_t target = kNone;
    bool crossing = false;
    for (;;) {
      if (constrained(h)) {
        crossing = true;
        break;
      }
      const HalfEdge g = twin(h);
      const std::uint32_t n = g.cell(), j = g.index();
      const std::uint32_t q = vertex(n, j);
      if (q == kInfinite) throw std::logic_error("Cdt2: a segment left the convex hull");
      crossed_.push_back(n);
      const int o = q == b ? 0 : orient2d(pa, pb, point(q));
      if (o == 0) {
        left_.push_back(q);
        left_out_.push_back(twin(HalfEdge(n, prev3(j))));   // inside: q -> y
        right_.push_back(q);
        right_out_.push_back(twin(HalfEdge(n, next3(j))));  // inside: x -> q
        target = q;
        break;
      }
      if (o > 0) {
        left_.push_back(q);
        left_out_.push_back(twin(HalfEdge(n, prev3(j))));
        h = HalfEdge(n, next3(j));  // x -> q
      } else {
        right_.push_back(q);
        right_out_.push_back(twin(HalfEdge(n, next3(j))));
        h = HalfEdge(n, prev3(j));  // q -> y
      }
    }

    if (crossing) {
      const std::uint32_t x = tail(h), y = head(h);
      const std::uint32_t other = c.constraint_[h.slot()];
      if (!split_crossings_)
        throw CrossingSegmentsError(piece.id, other, "constraint segments " + std::to_string(piece.id) + " and " +
                                                         std::to_string(other) + " cross (near vertices " + std::to_string(x) + " and " + std::to_string(y) + ")");
      if (crossing_budget_ == 0) throw Error("Cdt2: crossing segments keep splitting (budget exhausted)");
      --crossing_budget_;
      double p[2];
      intersection(pa, pb, point(x), point(y), p);
      const std::uint32_t w = insert_point(p, h.cell());
      c.report_.crossings.push_back({piece.id, other, w});
      if (w != x && w != y) {
        const HalfEdge e = find_edge(x, y);
        if (e.valid() && constrained(e)) {
          // The rounded point is off x-y: that constraint becomes a polyline through w.
          unconstrain(e);
          pieces_.push_back({x, w, other});
          pieces_.push_back({w, y, other});
        }
      }
      if (c.vertex_segment_[w] == kNone && w >= c.input_points_) c.vertex_segment_[w] = other;
      pieces_.push_back({w, b, piece.id});
      pieces_.push_back({a, w, piece.id});
      continue;
    }

    // Retriangulate: left polygon a, l1, ..., target (its region left of a -> target), right
    // polygon target, ..., r1, a; both with the convention of triangulate_polygon.
    // A vertex whose whole star the segment crosses hangs in the cavity: the chain goes out to
    // it and back (u, v, u). It is taken out and inserted again once the cavity is filled.
    hanging_.clear();
    remove_spikes(left_, left_out_);
    remove_spikes(right_, right_out_);
    const std::int32_t region = c.region_[crossed_.front()];
    for (const std::uint32_t s : crossed_) free_triangle(s);
    std::reverse(right_.begin(), right_.end());
    std::reverse(right_out_.begin(), right_out_.end());
    const HalfEdge hl = triangulate_polygon(left_, left_out_, 0, left_.size() - 1, region);
    const HalfEdge hr = triangulate_polygon(right_, right_out_, 0, right_.size() - 1, region);
    link(hl, hr);
    set_constraint(hl, piece.id);
    ++fresh_pieces_;
    if (target != b) pieces_.push_back({target, b, piece.id});
    for (const Hanging& hv : hanging_) {
      insert_in(hv.vertex, locate(point(hv.vertex), hl.cell()));
      if (hv.id != kNone) pieces_.push_back({hv.vertex, hv.to, hv.id});
    }
  }
}

void Cdt2Kernel::remove_spikes(std::vector<std::uint32_t>& chain, std::vector<HalfEdge>& outside) {
  std::size_t n = 0;  // kept so far (in place)
  for (std::size_t k = 0; k < chain.size(); ++k) {
    chain[n] = chain[k];
    if (k > 0) outside[n - 1] = outside[k - 1];
    ++n;
    while (n >= 3 && chain[n - 1] == chain[n - 3]) {
      // The spike chain[n-3] -> chain[n-2] -> chain[n-1]: its edge's constraint survives.
      hanging_.push_back({chain[n - 2], chain[n - 3], c.constraint_[outside[n - 3].slot()]});
      n -= 2;
    }
  }
  chain.resize(n);
  outside.resize(n - 1);
}

// The polygon chain[i..j] lies left of its base chain[i] -> chain[j]; outside[k] is the
// half-edge chain[k] -> chain[k+1] of the triangle beyond that polygon edge. Makes the
// constrained Delaunay triangles of the polygon and returns the half-edge on the base.
HalfEdge Cdt2Kernel::triangulate_polygon(std::span<const std::uint32_t> chain, std::span<const HalfEdge> outside,
                                         std::size_t i, std::size_t j, std::int32_t region) {
  if (j == i + 1) return outside[i];
  // The apex whose circle through the base holds no other chain vertex: the circles through
  // the base are nested on this side, so one scan finds it.
  std::size_t apex = i + 1;
  for (std::size_t k = i + 2; k < j; ++k)
    if (incircle_sos(point(chain[i]), point(chain[j]), point(chain[apex]), point(chain[k])) > 0) apex = k;
  const std::uint32_t t = new_triangle();
  set_triangle(t, chain[i], chain[j], chain[apex]);
  c.region_[t] = region;
  const HalfEdge right = triangulate_polygon(chain, outside, apex, j, region);
  link(HalfEdge(t, 0), right);
  c.constraint_[3 * std::size_t{t}] = c.constraint_[right.slot()];
  const HalfEdge left = triangulate_polygon(chain, outside, i, apex, region);
  link(HalfEdge(t, 1), left);
  c.constraint_[3 * std::size_t{t} + 1] = c.constraint_[left.slot()];
  return HalfEdge(t, 2);
}

}  // namespace tessera
