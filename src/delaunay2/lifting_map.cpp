// The Delaunay triangulation as the lower convex hull of the points lifted to the
// paraboloid z = x^2 + y^2 (seed 000, "lift P to R^{d+1} and compute the lower convex hull
// there"), built by the randomised incremental convex hull with a conflict graph
// (Clarkson and Shor 1989; de Berg, Cheong, van Kreveld and Overmars, "Computational
// Geometry", chapter 11).
//
// The predicates, without lifted coordinates in floating point:
//  * orient3d(a+, b+, c+, d+) of lifted points p+ = (x, y, x^2 + y^2) is exactly
//    incircle(a, b, c, d): det[p+ 1] and det[p |p|^2 1] are the same determinant (the
//    kernel's conventions, predicates.hpp), and both signs agree with the geometry:
//    orient3d > 0 iff d+ lies below the plane of a+, b+, c+ (a, b, c counter-clockwise
//    seen from above), incircle > 0 iff d is inside the circle of a, b, c. So the sign is
//    +1: "d+ below the plane of a+ b+ c+" is incircle(a, b, c, d) > 0. The kernel's
//    perturbation raises each lifted coordinate by an infinitesimal eps_i, so
//    incircle_sos is orient3d of the perturbed lifted points, never zero here since the
//    projected facets are never flat.
//  * Which side is lower is orient2d of the projections: a facet a+ b+ c+ is a lower one,
//    with its outer side below, when a, b, c turn counter-clockwise.
//
// The hull is closed by the point at infinity straight up (seed 000's lifting with one
// extra vertex, as CGAL's infinite vertex): then every point is in convex position (its
// lift is below every chord of the strictly convex paraboloid), and besides the lower
// facets the hull has one vertical facet (u+, v+, up) above each edge u -> v of the convex
// hull of the projections. A lifted point q+ sees that vertical facet when q is strictly
// beyond the edge's line, or on the open edge (q+ is then below the chord u+ v+, in the
// facet's plane but outside the hull): points on hull lines thus become vertices, and the
// vertical plane of collinear hull points is cut into one vertical facet per hull edge.
//
// The conflict graph holds, for every point not inserted yet, all the facets it sees.
// Inserting p removes the facets p sees (a connected region, bounded by the horizon),
// joins p to the horizon edges, and the points that see a new facet are found among those
// that saw one of the two old facets at its horizon edge (de Berg et al., lemma 11.6; for
// the vertical facets this is the convexity of the projected hull). In random order the
// expected total work is O(n log n).
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "algorithms.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/predicates.hpp"
#include "tessera/spatial_sort.hpp"

namespace tessera::detail {
namespace {

constexpr std::uint32_t kUp = kInfinite;  // the point at infinity straight up
constexpr std::uint32_t kDead = kFree;

inline std::uint32_t next3(std::uint32_t i) { return i == 2 ? 0 : i + 1; }
inline std::uint32_t prev3(std::uint32_t i) { return i == 0 ? 2 : i - 1; }

class LiftedHull {
public:
  // pts: the vertices' coordinates, vertex v at pts[2v], in insertion order.
  explicit LiftedHull(std::vector<double> pts)
      : pts_(std::move(pts)),
        m_(static_cast<std::uint32_t>(pts_.size() / 2)),
        point_head_(m_, kNone),
        mark_(m_, 0),
        start_of_(m_ + 1, kNone) {
    const std::size_t expected_facets = 2 * std::size_t{m_} + 8;
    facet_.reserve(3 * expected_facets);
    twin_.reserve(3 * expected_facets);
    facet_head_.reserve(expected_facets);
  }

  // Lower facets as counter-clockwise vertex triples.
  std::vector<std::uint32_t> run() {
    const std::vector<std::uint32_t> order = insertion_order();
    for (std::size_t k = 3; k < order.size(); ++k) insert(order[k]);
    std::vector<std::uint32_t> out;
    out.reserve(6 * std::size_t{m_});
    for (std::size_t f = 0; f < facet_.size() / 3; ++f) {
      const std::uint32_t* c = &facet_[3 * f];
      if (c[0] != kDead && c[0] != kUp && c[1] != kUp && c[2] != kUp) out.insert(out.end(), c, c + 3);
    }
    return out;
  }

private:
  const double* point(std::uint32_t v) const { return pts_.data() + 2 * std::size_t{v}; }

  static bool strictly_between(const double* a, const double* b, const double* p) {
    const int k = a[0] != b[0] ? 0 : 1;
    return (a[k] < p[k] && p[k] < b[k]) || (b[k] < p[k] && p[k] < a[k]);
  }

  // Whether q+ is strictly beyond the plane of facet f (see the file comment).
  bool sees(std::uint32_t f, std::uint32_t q) const {
    const std::uint32_t* c = &facet_[3 * std::size_t{f}];
    for (std::uint32_t i = 0; i < 3; ++i)
      if (c[i] == kUp) {
        const double* u = point(c[next3(i)]);
        const double* v = point(c[prev3(i)]);
        const int o = orient2d(u, v, point(q));
        return o != 0 ? o > 0 : strictly_between(u, v, point(q));
      }
    return incircle_sos(point(c[0]), point(c[1]), point(c[2]), point(q)) > 0;
  }

  std::uint32_t new_facet(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    std::uint32_t f;
    if (!free_facets_.empty()) {
      f = free_facets_.back();
      free_facets_.pop_back();
    } else {
      f = static_cast<std::uint32_t>(facet_.size() / 3);
      facet_.resize(facet_.size() + 3);
      twin_.resize(twin_.size() + 3);
      facet_head_.push_back(kNone);
    }
    facet_[3 * std::size_t{f}] = a;
    facet_[3 * std::size_t{f} + 1] = b;
    facet_[3 * std::size_t{f} + 2] = c;
    facet_head_[f] = kNone;
    return f;
  }

  void link(std::uint32_t h, std::uint32_t g) {
    twin_[h] = g;
    twin_[g] = h;
  }

  // Conflict arcs: each sits on the singly linked list of its facet (a facet's list is
  // only ever read whole or dropped whole) and on the doubly linked list of its point (a
  // point loses the arcs of each facet that dies).
  void add_arc(std::uint32_t f, std::uint32_t q) {
    std::uint32_t a;
    if (!free_arcs_.empty()) {
      a = free_arcs_.back();
      free_arcs_.pop_back();
    } else {
      a = static_cast<std::uint32_t>(arcs_.size());
      arcs_.emplace_back();
    }
    Arc& arc = arcs_[a];
    arc.facet = f;
    arc.point = q;
    arc.next_in_facet = facet_head_[f];
    facet_head_[f] = a;
    arc.prev_in_point = kNone;
    arc.next_in_point = point_head_[q];
    if (point_head_[q] != kNone) arcs_[point_head_[q]].prev_in_point = a;
    point_head_[q] = a;
  }

  void delete_facet(std::uint32_t f) {
    for (std::uint32_t a = facet_head_[f]; a != kNone;) {
      const Arc& arc = arcs_[a];
      if (arc.prev_in_point != kNone) arcs_[arc.prev_in_point].next_in_point = arc.next_in_point;
      else point_head_[arc.point] = arc.next_in_point;
      if (arc.next_in_point != kNone) arcs_[arc.next_in_point].prev_in_point = arc.prev_in_point;
      free_arcs_.push_back(a);
      a = arc.next_in_facet;
    }
    facet_head_[f] = kNone;
    facet_[3 * std::size_t{f}] = kDead;
    free_facets_.push_back(f);
  }

  // Points are inserted in the order of their numbers, but for the first three, which
  // must not be collinear: their lower facet and three vertical facets form the first
  // hull, and every other point's conflicts with them are tested.
  std::vector<std::uint32_t> insertion_order() {
    std::vector<std::uint32_t> order(m_);
    for (std::uint32_t i = 0; i < m_; ++i) order[i] = i;
    std::size_t k = 2;
    while (k < m_ && orient2d(point(order[0]), point(order[1]), point(order[k])) == 0) ++k;
    if (k >= m_) throw std::logic_error("delaunay2_lifting_map: the vertices are collinear");
    std::swap(order[2], order[k]);
    if (orient2d(point(order[0]), point(order[1]), point(order[2])) < 0) std::swap(order[0], order[1]);
    const std::uint32_t a = order[0], b = order[1], c = order[2];
    const std::uint32_t first[4] = {new_facet(a, b, c), new_facet(b, a, kUp), new_facet(c, b, kUp),
                                    new_facet(a, c, kUp)};
    // Twins by matching reversed edges among the twelve half-edges.
    for (const std::uint32_t f : first)
      for (std::uint32_t i = 0; i < 3; ++i)
        for (const std::uint32_t g : first)
          for (std::uint32_t j = 0; j < 3; ++j)
            if (facet_[3 * f + next3(i)] == facet_[3 * g + prev3(j)] &&
                facet_[3 * f + prev3(i)] == facet_[3 * g + next3(j)])
              twin_[3 * f + i] = 3 * g + j;
    for (std::size_t i = 3; i < m_; ++i)
      for (const std::uint32_t f : first)
        if (sees(f, order[i])) add_arc(f, order[i]);
    return order;
  }

  void insert(std::uint32_t p) {
    // The facets p+ sees, all of them on its conflict list.
    visible_.clear();
    for (std::uint32_t a = point_head_[p]; a != kNone; a = arcs_[a].next_in_point)
      visible_.push_back(arcs_[a].facet);
    if (visible_.empty()) throw std::logic_error("delaunay2_lifting_map: a lifted point sees no facet");
    ++step_;
    if (visible_stamp_.size() < facet_.size() / 3) visible_stamp_.resize(facet_.size() / 3, 0);
    for (const std::uint32_t f : visible_) visible_stamp_[f] = step_;

    // The horizon: edges between a visible and an invisible facet. Each gets a new facet
    // (u, v, p) with the orientation of the visible one, p opposite the old edge.
    horizon_.clear();
    for (const std::uint32_t f : visible_)
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::uint32_t outside = twin_[3 * f + i];
        if (visible_stamp_[outside / 3] == step_) continue;
        const std::uint32_t u = facet_[3 * f + next3(i)], v = facet_[3 * f + prev3(i)];
        const std::uint32_t g = new_facet(u, v, p);
        link(3 * g + 2, outside);
        start_of_[u == kUp ? m_ : u] = g;
        horizon_.push_back({g, f, outside / 3});
      }
    // Around p: (u, v, p) has edge 0 = v -> p, the twin of edge 1 = p -> v of the new
    // facet starting at v (the horizon is a simple cycle).
    for (const Horizon& h : horizon_) {
      const std::uint32_t v = facet_[3 * h.facet + 1];
      link(3 * h.facet, 3 * start_of_[v == kUp ? m_ : v] + 1);
    }
    // Conflicts of the new facets, from the two old facets at their horizon edge.
    for (const Horizon& h : horizon_) {
      if (++test_stamp_ == 0) {  // wrapped around: old marks could collide
        std::fill(mark_.begin(), mark_.end(), 0u);
        test_stamp_ = 1;
      }
      for (const std::uint32_t old : {h.visible, h.invisible})
        for (std::uint32_t a = facet_head_[old]; a != kNone; a = arcs_[a].next_in_facet) {
          const std::uint32_t q = arcs_[a].point;
          if (q == p || mark_[q] == test_stamp_) continue;
          mark_[q] = test_stamp_;
          if (sees(h.facet, q)) add_arc(h.facet, q);
        }
    }
    for (const std::uint32_t f : visible_) delete_facet(f);
  }

  struct Arc {
    std::uint32_t facet, point, next_in_facet, prev_in_point, next_in_point;
  };
  struct Horizon {
    std::uint32_t facet, visible, invisible;  // the new facet and the two old ones at its edge
  };

  std::vector<double> pts_;
  std::uint32_t m_;
  std::vector<std::uint32_t> facet_;  // three vertices per facet (kUp: the point at infinity)
  std::vector<std::uint32_t> twin_;   // half-edge 3f + i (opposite vertex i) -> the same edge
  std::vector<std::uint32_t> facet_head_, point_head_;
  std::vector<Arc> arcs_;
  std::vector<std::uint32_t> free_arcs_, free_facets_;
  std::vector<std::uint32_t> mark_;           // per point: the test_stamp_ it was last tested at
  std::vector<std::uint32_t> start_of_;       // per vertex (kUp last): the new facet starting there
  std::vector<std::uint32_t> visible_stamp_;  // per facet: the insertion step that saw it
  std::uint32_t step_ = 0;
  std::uint32_t test_stamp_ = 0;  // one per new facet
  std::vector<std::uint32_t> visible_;
  std::vector<Horizon> horizon_;
};

}  // namespace

std::vector<std::uint32_t> delaunay2_lifting_map(std::span<const double> xy,
                                                 std::span<const std::uint32_t> vertices) {
  std::vector<double> pts(2 * vertices.size());
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    pts[2 * k] = xy[2 * std::size_t{vertices[k]}];
    pts[2 * k + 1] = xy[2 * std::size_t{vertices[k]} + 1];
  }
  // A biased randomised insertion order keeps the expected O(n log n) of the random one
  // (Amenta, Choi and Rote, "Incremental constructions con BRIO"), and numbering the
  // points in that order puts the points that conflict with one facet, which are close
  // together, close together in memory too.
  const std::vector<std::uint32_t> order = brio_order_2d(pts, 0x5eed);
  std::vector<double> ordered(pts.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    ordered[2 * k] = pts[2 * std::size_t{order[k]}];
    ordered[2 * k + 1] = pts[2 * std::size_t{order[k]} + 1];
  }
  std::vector<std::uint32_t> triangles = LiftedHull(std::move(ordered)).run();
  for (std::uint32_t& v : triangles) v = vertices[order[v]];
  return triangles;
}

}  // namespace tessera::detail
