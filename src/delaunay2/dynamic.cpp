// Dynamic operations of Delaunay2: insertion after construction, removal, moving.
//
// Removal (seed 001: the triangles of DT(P \ v) inside the star of v are those of the
// Delaunay triangulation of v's link inside the star polygon, the link edges being
// Delaunay edges of both): the link is triangulated on its own with the same exact,
// perturbed insertion, the part inside the hole is kept and stitched in. For a hull
// vertex the infinite vertex belongs to the link and the small triangulation's own
// infinite triangles fill the outer part of the hole.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "builder.hpp"
#include "engine.hpp"
#include "tessera/delaunay2.hpp"
#include "../kernel/dynamic_inputs.hpp"
#include "../kernel/hidden_points.hpp"
#include "tessera/error.hpp"
#include "tessera/range.hpp"
#include "tessera/spatial_sort.hpp"

namespace tessera {
void Delaunay2::prepare_insertion() { in_cavity_.resize(tds_.tri.size() / 3, 0); }

void Delaunay2::index_vertex_cells() {
  vertex_cell_.assign(dimension_ == 2 ? input_size() : 0, kNone);
  if (dimension_ < 2) return;
  for (std::uint32_t t = 0; t < tds_.tri.size() / 3; ++t)
    for (int i = 0; i < 3; ++i)
      if (tds_.tri[3 * t + i] < kFree) vertex_cell_[tds_.tri[3 * t + i]] = t;
}

void Delaunay2::rebuild_from_live_points() {
  std::vector<std::uint32_t> live;
  std::vector<double> xy, w;
  for (std::uint32_t i = 0; i < input_size(); ++i)
    if (vertex_of_input_[i] != kNone) {
      live.push_back(i);
      xy.push_back(points_[2 * i]);
      xy.push_back(points_[2 * i + 1]);
      if (weighted()) w.push_back(weights_[i]);
    }
  const Delaunay2 sub(std::move(xy), w, {});
  auto global = [&](std::uint32_t v) { return v < kFree ? live[v] : v; };
  unhid_log_.insert(unhid_log_.end(), hidden_.begin(), hidden_.end());
  hidden_.resize(sub.hidden_.size());
  std::transform(sub.hidden_.begin(), sub.hidden_.end(), hidden_.begin(), global);
  hid_log_.insert(hid_log_.end(), hidden_.begin(), hidden_.end());
  hidden_grid_.forget();
  tds_.tri.resize(sub.tds_.tri.size());
  std::transform(sub.tds_.tri.begin(), sub.tds_.tri.end(), tds_.tri.begin(), global);
  tds_.adj = std::move(sub.tds_.adj);
  chain_.resize(sub.chain_.size());
  std::transform(sub.chain_.begin(), sub.chain_.end(), chain_.begin(), global);
  for (std::size_t k = 0; k < live.size(); ++k) vertex_of_input_[live[k]] = live[sub.vertex_of_input_[k]];
  tds_.free_slots = std::move(sub.tds_.free_slots);
  in_cavity_.assign(tds_.tri.size() / 3, 0);
  dimension_ = sub.dimension_;
  vertex_count_ = sub.vertex_count_;
  finite_triangles_ = sub.finite_triangles_;
  walk_start_ = 0;
  index_vertex_cells();
}

void Delaunay2::track_magnitudes(std::span<const double> xy) {
  detail::track_magnitudes(xy, smallest_magnitude_, largest_magnitude_);
}

std::uint32_t Delaunay2::insert(double x, double y) {
  const double xy[2] = {x, y};
  return insert(std::span<const double>(xy, 2));
}

std::uint32_t Delaunay2::insert(std::span<const double> xy) { return append(xy, {}); }

std::uint32_t Delaunay2::append(std::span<const double> xy, std::span<const double> weights) {
  if (xy.size() % 2 != 0)
    throw InputError("2D points need an even number of coordinates, got " + std::to_string(xy.size()));
  if (input_size() + xy.size() / 2 > kMaxPoints) throw InputError("too many points");
  detail::check_new_points(xy, 2, smallest_magnitude_, largest_magnitude_, weights);
  track_magnitudes(xy);
  detail::track_weight_magnitudes(weights, smallest_magnitude_, largest_magnitude_);
  const auto first = static_cast<std::uint32_t>(input_size());
  const std::size_t count = xy.size() / 2;
  points_.insert(points_.end(), xy.begin(), xy.end());
  weights_.insert(weights_.end(), weights.begin(), weights.end());
  for (std::size_t k = 0; k < count; ++k) vertex_of_input_.push_back(first + static_cast<std::uint32_t>(k));
  live_inputs_ += count;
  if (count == 0) return first;
  if (dimension_ < 2) {
    rebuild_from_live_points();
    return first;
  }
  std::vector<std::uint32_t> ids;
  if (count == 1) {
    ids.push_back(first);
  } else {
    ids = hilbert_order_2d(xy);
    for (std::uint32_t& k : ids) k += first;
  }
  insert_vertices(ids);
  return first;
}

namespace {

// The dynamic insertion under test C (dimension 2).
template <ConflictTest2 C>
void insert_with(detail::Triangulation2& dt, std::span<const std::uint32_t> ids) {
  dt.in_cavity_.resize(dt.tds_.tri.size() / 3, 0);
  dt.vertex_cell_.resize(dt.input_size(), kNone);
  Builder2<C> builder(dt);
  std::uint32_t hint = dt.walk_start_;
  for (const std::uint32_t v : ids) hint = builder.insert(v, hint);
  // A hidden point is no vertex: new ones never were, swallowed ones were counted.
  dt.vertex_count_ += ids.size() - builder.merged_ - builder.hidden_.size();
  dt.finite_triangles_ = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(dt.finite_triangles_) + builder.finite_delta_);
  dt.walk_start_ = hint;
  if constexpr (C::kHides) {
    for (const std::uint32_t h : builder.hidden_) dt.vertex_cell_[h] = kNone;
    dt.hidden_.insert(dt.hidden_.end(), builder.hidden_.begin(), builder.hidden_.end());
    dt.hid_log_.insert(dt.hid_log_.end(), builder.hidden_.begin(), builder.hidden_.end());
  }
}

}  // namespace

void Delaunay2::insert_vertices(std::span<const std::uint32_t> ids) {
  if (!weighted()) return insert_with<InCircle2>(*this, ids);
  const std::size_t before = hidden_.size();
  insert_with<PowerTest2>(*this, ids);
  detail::index_hidden<2>(engine(), before);
}

bool Delaunay2::is_hidden_vertex(std::uint32_t v) {
  detail::make_hidden_grid<2>(engine());
  return hidden_grid_.hidden(v);
}

void Delaunay2::remove(std::uint32_t id) {
  // (Hidden points are inputs that are their own vertex too.)
  const std::uint32_t v =
      detail::remove_inputs_of(vertex_of_input_, id, live_inputs_, vertex_count_ + hidden_.size());
  if (weighted() && is_hidden_vertex(v)) {
    detail::unhide<2>(engine(), v);  // in no triangle: nothing else changes
    return;
  }
  --vertex_count_;
  if (dimension_ < 2 || vertex_count_ < 3) {
    rebuild_from_live_points();
    return;
  }
  prepare_insertion();
  remove_vertex(v);
  if (finite_triangles_ == 0) rebuild_from_live_points();  // the rest is collinear
}

void Delaunay2::remove_vertex(std::uint32_t v) {
  if (!weighted()) return detail::remove_vertex2<InCircle2>(*this, v);
  // The hidden points that may come back lie in the hole, inside the box of v's link (a
  // hidden point is in the closed hull, so the infinite triangles add nothing).
  double lo[2] = {points_[2 * std::size_t{v}], points_[2 * std::size_t{v} + 1]}, hi[2] = {lo[0], lo[1]};
  tds_.for_each_edge_from(v, vertex_cell_[v], [&](HalfEdge h) {
    const std::uint32_t u = tds_.destination(h);
    if (u == kInfinite) return;
    for (int k = 0; k < 2; ++k)
      lo[k] = std::min(lo[k], points_[2 * std::size_t{u} + k]), hi[k] = std::max(hi[k], points_[2 * std::size_t{u} + k]);
  });
  detail::remove_vertex2<PowerTest2>(*this, v);
  if (finite_triangles_ == 0) return;  // (rebuilt by the caller)
  const std::vector<std::uint32_t> near = detail::take_hidden_near<2>(engine(), lo, hi);
  if (!near.empty()) insert_vertices(near);
}

namespace detail {

template <ConflictTest2 C>
void triangulate_small2(Triangulation2& dt, std::span<const double> xy) {
  const std::size_t n = xy.size() / 2;
  dt.tds_.tri.clear();
  dt.tds_.adj.clear();
  dt.tds_.free_slots.clear();
  dt.in_cavity_.clear();
  dt.chain_.clear();
  dt.vertex_cell_.clear();
  dt.hidden_.clear();
  dt.points_.assign(xy.begin(), xy.end());
  // Distinct points (a link); collinear ones leave the dimension at 1.
  std::size_t c = 2;
  while (c < n && orient2d(&xy[0], &xy[2], &xy[2 * c]) == 0) ++c;
  if (c >= n) {
    dt.dimension_ = 1;
    return;
  }
  dt.dimension_ = 2;
  // Links are small: in their own order unless large (a point among many cocircular).
  std::vector<std::uint32_t> order;
  if (n > 64) {
    order = hilbert_order_2d(xy);
  } else {
    order.resize(n);
    std::iota(order.begin(), order.end(), 0u);
  }
  Builder2<C>(dt, std::move(order)).build();
}


template <ConflictTest2 C>
void fill_star_polygon2(Triangulation2& dt, std::span<const std::uint32_t> link, std::span<const HalfEdge> outside) {
  // The hole of an interior vertex is the polygon of its link, star-shaped, and the
  // triangles that fill it are Delaunay triangles of the remaining points (seed 001), so
  // their circumcircles are empty of every link vertex. Hence the triangle on the inner
  // side of a hole edge has the apex that, of the candidates left of the edge, has no
  // other in its circle: the first one the pencil of circles through the edge meets. The
  // apex cuts the polygon into two smaller ones, filled the same way: O(d^2) predicates
  // for degree d (about 6 on average), no allocation.
  //
  // Polygon (a, b): link vertices a, a+1, ..., b (indices into link), closed by its base
  // edge link[b] -> link[a], the interior on the left; `parent` is the half-edge beyond the
  // base. Link edge j (link[j] -> link[j+1]) has outside[j] beyond it.
  struct Polygon {
    std::uint32_t a, b;
    HalfEdge parent;
  };
  thread_local std::vector<Polygon> pending;
  Builder2<C> builder(dt);
  const std::uint32_t d = static_cast<std::uint32_t>(link.size());
  auto point = [&](std::uint32_t j) { return &dt.points_[2 * std::size_t{link[j]}]; };
  pending.assign(1, {0, d - 1, outside[d - 1]});
  while (!pending.empty()) {
    const Polygon p = pending.back();
    pending.pop_back();
    const double* from = point(p.b);
    const double* to = point(p.a);
    std::uint32_t apex = kNone;
    for (std::uint32_t k = p.a + 1; k < p.b; ++k) {
      const std::uint32_t ids[3] = {link[p.b], link[p.a], apex == kNone ? kNone : link[apex]};
      if (orient2d(from, to, point(k)) > 0 &&
          (apex == kNone || builder.conflict_.in_conflict(from, to, point(apex), point(k), ids, link[k])))
        apex = k;
    }
    // Triangle (link[b], link[a], link[apex]): edge 2 is the base, edge 0 runs
    // link[a] -> link[apex], edge 1 link[apex] -> link[b].
    const std::uint32_t t = builder.new_triangle(link[p.b], link[p.a], link[apex]);
    builder.link(HalfEdge(t, 2), p.parent);
    if (apex == p.a + 1) builder.link(HalfEdge(t, 0), outside[p.a]);
    else pending.push_back({p.a, apex, HalfEdge(t, 0)});
    if (p.b == apex + 1) builder.link(HalfEdge(t, 1), outside[apex]);
    else pending.push_back({apex, p.b, HalfEdge(t, 1)});
  }
  // d triangles were removed, d - 2 made, all finite.
  dt.finite_triangles_ -= 2;
}

template <ConflictTest2 C>
void remove_vertex2(Triangulation2& dt, std::uint32_t v) {
  // The star of v counter-clockwise: slot star[j] = (v, link[j], link[j+1]); outside[j]
  // is the half-edge beyond its link edge link[j] -> link[j+1]. Scratch reused from
  // removal to removal, so that a removal allocates nothing.
  thread_local std::vector<std::uint32_t> star, link;
  thread_local std::vector<HalfEdge> outside;
  star.clear();
  link.clear();
  outside.clear();
  std::size_t finite_star = 0;
  dt.tds_.for_each_edge_from(v, dt.vertex_cell_[v], [&](HalfEdge h) {
    const std::uint32_t t = h.cell();
    star.push_back(t);
    link.push_back(dt.tds_.destination(h));
    outside.push_back(dt.tds_.twin(h.next()));  // beyond the edge opposite v
    finite_star += !dt.tds_.is_infinite(t);
  });
  const std::size_t m = star.size();
  for (const std::uint32_t s : star) {
    dt.tds_.tri[3 * std::size_t{s}] = kFree;
    dt.tds_.free_slots.push_back(s);
  }
  dt.vertex_cell_[v] = kNone;
  if (std::find(link.begin(), link.end(), kInfinite) == link.end()) {
    fill_star_polygon2<C>(dt, link, outside);
    dt.walk_start_ = dt.vertex_cell_[link[0]];
    return;
  }

  // The finite link vertices, triangulated on their own; local numbers in link order.
  std::vector<std::uint32_t> local_to_global, link_local(m);
  std::vector<double> xy;
  for (std::size_t j = 0; j < m; ++j) {
    if (link[j] == kInfinite) {
      link_local[j] = kInfinite;
      continue;
    }
    link_local[j] = static_cast<std::uint32_t>(local_to_global.size());
    local_to_global.push_back(link[j]);
    xy.push_back(dt.points_[2 * std::size_t{link[j]}]);
    xy.push_back(dt.points_[2 * std::size_t{link[j]} + 1]);
  }
  // Which link edge (index j) a directed local edge is, if any, in constant time: every
  // link vertex starts exactly one link edge.
  std::vector<std::size_t> edge_from(local_to_global.size() + 1, m);  // m: starts none
  for (std::size_t j = 0; j < m; ++j)
    edge_from[link_local[j] == kInfinite ? local_to_global.size() : link_local[j]] = j;
  auto link_edge = [&](std::uint32_t from, std::uint32_t to) -> std::size_t {
    const std::size_t j = edge_from[from == kInfinite ? local_to_global.size() : from];
    return j < m && link_local[(j + 1) % m] == to ? j : m;
  };

  Builder2<C> builder(dt);
  builder.finite_delta_ = -static_cast<std::ptrdiff_t>(finite_star);

  // Reused from removal to removal: its storage keeps its capacity.
  thread_local Triangulation2 hole;
  hole.weights_.clear();
  if (!dt.weights_.empty())
    for (const std::uint32_t u : local_to_global) hole.weights_.push_back(dt.weights_[u]);
  triangulate_small2<C>(hole, xy);
  if (hole.dimension_ < 2) {
    // A hull vertex whose finite link is a straight chain: the chain becomes hull.
    std::vector<std::uint32_t> made(m, kNone);
    for (std::size_t j = 0; j < m; ++j)
      if (link[j] != kInfinite && link[(j + 1) % m] != kInfinite) {
        made[j] = builder.new_triangle(link[j], link[(j + 1) % m], kInfinite);
        builder.link(HalfEdge(made[j], 2), outside[j]);
      }
    for (std::size_t j = 0; j < m; ++j) {
      if (made[j] == kNone) continue;
      const std::size_t next = (j + 1) % m;  // edge link[j+1] -> inf
      const std::size_t previous = (j + m - 1) % m;
      if (made[next] != kNone) builder.link(HalfEdge(made[j], 0), HalfEdge(made[next], 1));
      else builder.link(HalfEdge(made[j], 0), outside[next]);
      if (made[previous] == kNone) builder.link(HalfEdge(made[j], 1), outside[previous]);
    }
  } else {
    // Flood the hole's triangles from the inner side of every link edge.
    const auto& htri = hole.tds_.tri;
    const std::size_t slots = htri.size() / 3;
    std::vector<std::uint32_t> made(slots, kNone);
    std::vector<std::uint32_t> queue;
    for (std::uint32_t s = 0; s < slots; ++s) {
      if (hole.tds_.is_free(s)) continue;
      for (std::uint32_t i = 0; i < 3; ++i)
        if (link_edge(htri[3 * s + next3(i)], htri[3 * s + prev3(i)]) < m && made[s] == kNone) {
          made[s] = 0;
          queue.push_back(s);
        }
    }
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const std::uint32_t s = queue[q];
      for (std::uint32_t i = 0; i < 3; ++i) {
        if (link_edge(htri[3 * s + next3(i)], htri[3 * s + prev3(i)]) < m) continue;
        const std::uint32_t n = hole.tds_.neighbor(s, i);
        if (made[n] == kNone) {
          made[n] = 0;
          queue.push_back(n);
        }
      }
    }
    auto global = [&](std::uint32_t u) { return u == kInfinite ? kInfinite : local_to_global[u]; };
    for (const std::uint32_t s : queue)
      made[s] = builder.new_triangle(global(htri[3 * s]), global(htri[3 * s + 1]), global(htri[3 * s + 2]));
    for (const std::uint32_t s : queue)
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::size_t j = link_edge(htri[3 * s + next3(i)], htri[3 * s + prev3(i)]);
        const HalfEdge here(made[s], i);
        if (j < m) {
          builder.link(here, outside[j]);
        } else {
          const HalfEdge h = hole.tds_.twin({s, i});
          builder.link(here, HalfEdge(made[h.cell()], h.index()));
        }
      }
  }
  // The star's slots were marked free above; the two the new triangles did not reuse stay so.
  dt.finite_triangles_ = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(dt.finite_triangles_) + builder.finite_delta_);
  dt.walk_start_ = dt.vertex_cell_[link[0] != kInfinite ? link[0] : link[1]];
}

template void remove_vertex2<InCircle2>(Triangulation2&, std::uint32_t);
template void remove_vertex2<PowerTest2>(Triangulation2&, std::uint32_t);

}  // namespace detail

void Delaunay2::move(std::uint32_t id, double x, double y) {
  const double xy[2] = {x, y};
  relocate(id, xy, nullptr);
}

void Delaunay2::relocate(std::uint32_t id, const double* xy, const double* weight) {
  if (id >= input_size()) throw InputError("no point " + std::to_string(id) + " to move");
  if (vertex_of_input_[id] == kNone) throw InputError("point " + std::to_string(id) + " is removed");
  const std::span<const double> new_weight = weight != nullptr ? std::span<const double>(weight, 1) : std::span<const double>();
  detail::check_new_points(std::span<const double>(xy, 2), 2, smallest_magnitude_, largest_magnitude_, new_weight);
  track_magnitudes(std::span<const double>(xy, 2));
  detail::track_weight_magnitudes(new_weight, smallest_magnitude_, largest_magnitude_);
  const std::uint32_t v = vertex_of_input_[id];
  // Take the point out alone: other inputs merged onto its vertex stay where they are.
  const std::uint32_t heir =
      detail::heir_of(vertex_of_input_, id, v, live_inputs_, vertex_count_ + hidden_.size());
  if (v != id) {
    vertex_of_input_[id] = kNone;  // a merged duplicate: its vertex stays
    --live_inputs_;
  } else if (heir != kNone) {
    // The vertex stays for the others, under the smallest of their ids.
    prepare_insertion();
    for (auto& r : vertex_of_input_)
      if (r == v) r = heir;
    if (weighted() && is_hidden_vertex(v)) {
      detail::unhide<2>(engine(), v);
      detail::hide<2>(engine(), heir);
    } else if (dimension_ < 2) {
      std::replace(chain_.begin(), chain_.end(), v, heir);
    } else {
      std::replace(tds_.tri.begin(), tds_.tri.end(), v, heir);
      vertex_cell_[heir] = vertex_cell_[v];
      vertex_cell_[v] = kNone;
    }
    --live_inputs_;
  } else {
    remove(id);
  }
  points_[2 * std::size_t{id}] = xy[0];
  points_[2 * std::size_t{id} + 1] = xy[1];
  if (weight != nullptr) weights_[id] = *weight;
  vertex_of_input_[id] = id;
  ++live_inputs_;
  if (dimension_ < 2) {
    rebuild_from_live_points();
    return;
  }
  insert_vertices(std::span<const std::uint32_t>(&id, 1));
}

}  // namespace tessera
