// Removal and moving of vertices of a Delaunay3.
//
// Removal (seed 001, and CGAL's approach): the cells of DT(P \ v) inside the star of v
// are cells of the Delaunay triangulation of v's link alone. A cell of DT(P \ v) has an
// empty sphere, hence empty of link vertices too; the link facets are facets of cells
// outside the star, which stay, so they are faces of both. The link is therefore
// triangulated on its own, with the same exact predicates and the same perturbation
// (lexicographic, so ids do not matter), and the cells inside the hole are copied in:
// those reached from the link facets, on v's side, without crossing a link facet. For a
// hull vertex the infinite vertex belongs to the link, and the small triangulation's own
// infinite cells fill the part of the hole outside the new hull.
//
// When the finite link vertices are coplanar (a hull vertex over a flat link, as at the
// corners of a grid) nothing finite fills the hole: the link's finite facets become hull
// triangles, and each finite cell of the star turns into the infinite cell beyond its
// facet. The same holds in dimension 2, where the cells are cones from the apex.
#include <algorithm>
#include <cassert>
#include <tuple>

#include "../kernel/dynamic_inputs.hpp"
#include "engine.hpp"
#include "../kernel/hidden_points.hpp"
#include "points3.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"

namespace tessera {
namespace {

int index_of(const std::uint32_t* c, std::uint32_t v) {
  return c[0] == v ? 0 : c[1] == v ? 1 : c[2] == v ? 2 : 3;
}

// An oriented triangle with its smallest id first: the same key for the three rotations.
struct OrientedFacet {
  std::uint32_t a, b, c;
  std::uint32_t cell, facet;  // where it was found
  bool same(const OrientedFacet& o) const { return a == o.a && b == o.b && c == o.c; }
};

OrientedFacet oriented_facet(const std::uint32_t* c, std::uint32_t i, std::uint32_t cell) {
  const std::uint8_t* f = Tds3::kFacetVertex[i];
  std::uint32_t a = c[f[0]], b = c[f[1]], d = c[f[2]];
  if (b < a && b < d) std::tie(a, b, d) = std::make_tuple(b, d, a);
  else if (d < a && d < b) std::tie(a, b, d) = std::make_tuple(d, a, b);
  return {a, b, d, cell, i};
}

}  // namespace

void Delaunay3::remove(std::uint32_t id) {
  // (Hidden points are inputs that are their own vertex too.)
  const std::uint32_t v =
      detail::remove_inputs_of(vertex_of_input_, id, live_inputs_, vertex_count_ + hidden_.size());
  if (weighted() && is_hidden_vertex(v)) {
    detail::unhide<3>(engine(), v);  // in no cell: nothing else changes
    return;
  }
  --vertex_count_;
  if (dimension_ < 2) {
    // Along the line: the chain loses the vertex, its order stays.
    chain_.erase(std::find(chain_.begin(), chain_.end(), v));
    dimension_ = chain_.empty() ? -1 : chain_.size() == 1 ? 0 : 1;
    return;
  }
  if (!remove_vertex(v)) rebuild();
}

std::vector<std::uint32_t> Delaunay3::star_of(std::uint32_t v) {
  // Removals and renames start from a vertex: the map pays from the first.
  if (vertex_cell_.empty()) vertex_cell_ = tds_.cell_per_vertex(input_size());
  std::vector<std::uint32_t> star;
  IdSet seen;
  tds_.star(v, find_cell(v), seen, star);
  return star;
}

bool Delaunay3::remove_vertex(std::uint32_t v) {
  const std::vector<std::uint32_t> star = star_of(v);
  if (!weighted()) return detail::remove_vertex3<InSphere3>(*this, v, star);
  // The hidden points that may come back lie in the hole, inside the box of its vertices
  // (a hidden point is in the closed hull, so the infinite cells add nothing).
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const std::uint32_t t : star)
    for (int i = 0; i < 4; ++i) {
      const std::uint32_t u = tds_.vertex(t, i);
      if (u >= kApex) continue;
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], point(u)[k]), hi[k] = std::max(hi[k], point(u)[k]);
    }
  if (!detail::remove_vertex3<PowerTest3>(*this, v, star)) return false;
  restore_hidden(lo, hi);
  return true;
}

namespace detail {

template <ConflictTest3 C>
bool remove_vertex3(Triangulation3& dt, std::uint32_t v, const std::vector<std::uint32_t>& star) {
  // The link: the facet opposite v of every star cell, with the cell beyond it.
  std::vector<std::uint32_t> link;  // the link's vertices (the infinite one, the apex included)
  std::size_t finite_star = 0;
  bool infinite_in_star = false;
  for (const std::uint32_t t : star) {
    const std::uint32_t* c = &dt.tds_.tet[4 * std::size_t{t}];
    const bool infinite = std::find(c, c + 4, kInfinite) != c + 4;
    for (std::uint32_t i = 0; i < 4; ++i)
      if (c[i] != v) link.push_back(c[i]);
    finite_star += !infinite;
    infinite_in_star |= infinite;
  }
  std::sort(link.begin(), link.end());
  link.erase(std::unique(link.begin(), link.end()), link.end());
  if (link.back() == kInfinite) link.pop_back();  // (kInfinite is the largest id)

  // Coplanar finite link vertices: v is a hull vertex over a flat link.
  bool flat = link.size() < 4;
  if (!flat) {
    std::size_t k = 2;
    while (k < link.size() && detail::collinear(dt.point(link[0]), dt.point(link[1]), dt.point(link[k]))) ++k;
    const std::uint32_t c = k < link.size() ? link[k] : kNone;
    flat = true;
    for (std::size_t j = 2; j < link.size() && flat && c != kNone; ++j)
      flat = orient3d(dt.point(link[0]), dt.point(link[1]), dt.point(c), dt.point(link[j])) == 0;
  }
  const std::uint32_t finite_cells_before = static_cast<std::uint32_t>(dt.finite_cells_);
  if (flat) {
    assert(infinite_in_star);
    if (finite_star == finite_cells_before || !infinite_in_star) return false;  // the rest is flat
    // Each finite star cell becomes the infinite cell beyond its link facet (v is strictly
    // beyond it, so the infinite vertex takes v's place with the orientation kept); the
    // infinite star cells go, their neighbours beyond the link meet the converted cells.
    for (const std::uint32_t t : star) {
      std::uint32_t* c = &dt.tds_.tet[4 * std::size_t{t}];
      if (std::find(c, c + 4, kInfinite) != c + 4) continue;
      c[index_of(c, v)] = kInfinite;
    }
    for (const std::uint32_t t : star) {
      const std::uint32_t* c = &dt.tds_.tet[4 * std::size_t{t}];
      if (std::find(c, c + 4, v) != c + 4) continue;  // an infinite star cell, to go
      for (std::uint32_t i = 0; i < 4; ++i) {
        const std::uint32_t n = dt.tds_.neighbor(t, i);
        const int at = dt.tds_.index_of(n, v);
        if (at < 0) continue;  // a converted cell or beyond the link
        // n is an infinite star cell (v, x, y, inf): what lies beyond its link facet.
        dt.tds_.link({t, i}, dt.tds_.mirror({n, static_cast<std::uint32_t>(at)}));
      }
    }
    for (const std::uint32_t t : star) {
      std::uint32_t* c = &dt.tds_.tet[4 * std::size_t{t}];
      if (std::find(c, c + 4, v) == c + 4) {
        dt.walk_start_ = t;
        dt.note_cell(t);
        continue;
      }
      std::fill(c, c + 4, kFree);
      dt.tds_.free_slots.push_back(t);
    }
    dt.finite_cells_ -= finite_star;
    dt.last_query_.cell.store(kNone, std::memory_order_relaxed);
    return true;
  }

  // The link's own Delaunay triangulation; its vertex k is link[k].
  std::vector<double> xyz;
  xyz.reserve(3 * link.size());
  for (const std::uint32_t u : link) xyz.insert(xyz.end(), dt.point(u), dt.point(u) + 3);
  Triangulation3 sub;
  track_magnitudes(xyz, sub.smallest_magnitude_, sub.largest_magnitude_);
  if (!dt.weights_.empty())  // (weighted: the apex, in dimension 2, weighs 0 as in the tests)
    for (const std::uint32_t u : link) sub.weights_.push_back(u < kApex ? dt.weights_[u] : 0.0);
  build3<C>(sub, xyz, 0, 1);
  if (sub.dimension_ != 3) return false;  // (cannot happen: the link is not flat)
  auto global = [&](std::uint32_t u) { return u < kApex ? link[u] : u; };
  const std::size_t sub_cells = sub.tds_.tet.size() / 4;

  // Match the link facets, as their star cells see them (from v's side), with the facets
  // of the small triangulation's cells seen the same way: those cells are on v's side. The
  // link facets go in a small open-addressing table.
  std::vector<OrientedFacet> link_facets;
  link_facets.reserve(star.size());
  for (const std::uint32_t t : star) {
    const std::uint32_t* c = &dt.tds_.tet[4 * std::size_t{t}];
    link_facets.push_back(oriented_facet(c, static_cast<std::uint32_t>(index_of(c, v)), t));
  }
  std::size_t mask = 15;
  while (mask < 2 * link_facets.size()) mask = 2 * mask + 1;
  auto slot = [mask](const OrientedFacet& f) {
    return static_cast<std::size_t>((f.a * 0x9E3779B1u) ^ (f.b * 0x85EBCA77u) ^ (f.c * 0xC2B2AE3Du)) & mask;
  };
  std::vector<std::uint32_t> table(mask + 1, kNone);
  for (std::uint32_t k = 0; k < link_facets.size(); ++k) {
    std::size_t h = slot(link_facets[k]);
    while (table[h] != kNone) h = (h + 1) & mask;
    table[h] = k;
  }
  // Per sub cell facet: the index into link_facets of the link facet it is, or kNone.
  std::vector<std::uint32_t> on_link(4 * sub_cells, kNone);
  std::vector<std::uint32_t> inside;  // sub cells in the hole
  std::vector<std::uint8_t> is_inside(sub_cells, 0);
  std::size_t matched = 0;
  for (std::uint32_t s = 0; s < sub_cells; ++s) {
    const std::uint32_t* sc = &sub.tds_.tet[4 * std::size_t{s}];
    if (sc[0] == kFree) continue;
    const std::uint32_t c[4] = {global(sc[0]), global(sc[1]), global(sc[2]), global(sc[3])};
    for (std::uint32_t j = 0; j < 4; ++j) {
      const OrientedFacet f = oriented_facet(c, j, s);
      std::size_t h = slot(f);
      while (table[h] != kNone && !link_facets[table[h]].same(f)) h = (h + 1) & mask;
      if (table[h] == kNone) continue;
      on_link[4 * std::size_t{s} + j] = table[h];
      ++matched;
      if (!is_inside[s]) {
        is_inside[s] = 1;
        inside.push_back(s);
      }
    }
  }
  if (matched != link_facets.size()) {
    assert(!"Delaunay3::remove: a link facet is not in the link's triangulation");
    return false;
  }
  // Fill the hole: the sub cells reached without crossing the link.
  for (std::size_t q = 0; q < inside.size(); ++q) {
    const std::uint32_t s = inside[q];
    for (std::uint32_t j = 0; j < 4; ++j) {
      if (on_link[4 * std::size_t{s} + j] != kNone) continue;
      const std::uint32_t n = sub.tds_.neighbor(s, j);
      if (!is_inside[n]) {
        is_inside[n] = 1;
        inside.push_back(n);
      }
    }
  }

  // The beyond-link neighbours, read before the star's slots are reused.
  std::vector<std::uint32_t> beyond(link_facets.size());
  for (std::size_t a = 0; a < link_facets.size(); ++a)
    beyond[a] = dt.tds_.mirror({link_facets[a].cell, link_facets[a].facet}).code();
  // Slots for the new cells: the star's, then free ones, then new ones.
  std::vector<std::uint32_t> slot_of(sub_cells, kNone);
  std::size_t reused = 0;
  for (const std::uint32_t s : inside) {
    std::uint32_t g;
    if (reused < star.size()) {
      g = star[reused++];
    } else if (!dt.tds_.free_slots.empty()) {
      g = dt.tds_.free_slots.back();
      dt.tds_.free_slots.pop_back();
    } else {
      g = static_cast<std::uint32_t>(dt.tds_.tet.size() / 4);
      if (g >= (std::size_t{1} << 30)) throw Error("Delaunay3: more than 2^30 cells");
      dt.tds_.tet.resize(dt.tds_.tet.size() + 4);
      dt.tds_.adj.resize(dt.tds_.adj.size() + 4, kNone);
    }
    slot_of[s] = g;
  }
  for (std::size_t k = reused; k < star.size(); ++k) {
    std::fill(&dt.tds_.tet[4 * std::size_t{star[k]}], &dt.tds_.tet[4 * std::size_t{star[k]}] + 4, kFree);
    dt.tds_.free_slots.push_back(star[k]);
  }
  std::size_t finite_new = 0;
  for (const std::uint32_t s : inside) {
    const std::uint32_t g = slot_of[s];
    std::uint32_t* c = &dt.tds_.tet[4 * std::size_t{g}];
    for (std::uint32_t j = 0; j < 4; ++j) c[j] = global(sub.tds_.tet[4 * std::size_t{s} + j]);
    finite_new += std::find(c, c + 4, kInfinite) == c + 4;
    dt.note_cell(g);
    for (std::uint32_t j = 0; j < 4; ++j) {
      const std::uint32_t a = on_link[4 * std::size_t{s} + j];
      if (a != kNone) {
        dt.tds_.link({g, j}, Facet::from_code(beyond[a]));
      } else {
        const Facet h = sub.tds_.mirror({s, j});
        dt.tds_.adj[4 * std::size_t{g} + j] = Facet(slot_of[h.cell()], h.index()).code();
      }
    }
  }
  dt.finite_cells_ = dt.finite_cells_ - finite_star + finite_new;
  dt.walk_start_ = slot_of[inside[0]];
  dt.last_query_.cell.store(kNone, std::memory_order_relaxed);
  return true;
}

template bool remove_vertex3<InSphere3>(Triangulation3&, std::uint32_t, const std::vector<std::uint32_t>&);
template bool remove_vertex3<PowerTest3>(Triangulation3&, std::uint32_t, const std::vector<std::uint32_t>&);

}  // namespace detail

void Delaunay3::rename_vertex(std::uint32_t v, std::uint32_t id) {
  for (auto& r : vertex_of_input_)
    if (r == v) r = id;
  if (weighted() && is_hidden_vertex(v)) {
    detail::unhide<3>(engine(), v);
    detail::hide<3>(engine(), id);
    return;
  }
  if (dimension_ < 2) {
    std::replace(chain_.begin(), chain_.end(), v, id);
    return;
  }
  const std::vector<std::uint32_t> star = star_of(v);
  for (const std::uint32_t t : star) {
    std::uint32_t* c = &tds_.tet[4 * std::size_t{t}];
    c[index_of(c, v)] = id;
  }
  vertex_cell_[id] = star[0];
}

void Delaunay3::move(std::uint32_t id, double x, double y, double z) {
  const double xyz[3] = {x, y, z};
  relocate(id, xyz, nullptr);
}

void Delaunay3::relocate(std::uint32_t id, const double* xyz, const double* weight) {
  if (id >= input_size()) throw InputError("no point " + std::to_string(id) + " to move");
  if (vertex_of_input_[id] == kNone) throw InputError("point " + std::to_string(id) + " is removed");
  const std::span<const double> new_weight = weight != nullptr ? std::span<const double>(weight, 1) : std::span<const double>();
  detail::check_new_points(std::span<const double>(xyz, 3), 3, smallest_magnitude_, largest_magnitude_, new_weight);
  track_magnitudes(std::span<const double>(xyz, 3));
  detail::track_weight_magnitudes(new_weight, smallest_magnitude_, largest_magnitude_);
  // Take the point out alone: other inputs merged onto its vertex stay, under the
  // smallest of their ids.
  const std::uint32_t v = vertex_of_input_[id];
  const std::uint32_t heir =
      detail::heir_of(vertex_of_input_, id, v, live_inputs_, vertex_count_ + hidden_.size());
  if (v != id) {
    vertex_of_input_[id] = kNone;
    --live_inputs_;
  } else if (heir != kNone) {
    rename_vertex(v, heir);
    vertex_of_input_[id] = kNone;
    --live_inputs_;
  } else {
    remove(id);
  }
  std::copy(xyz, xyz + 3, &points_[3 * std::size_t{id}]);
  if (weight != nullptr) weights_[id] = *weight;
  vertex_of_input_[id] = id;
  ++live_inputs_;
  if (dimension_ < 3) {
    // A change of dimension is likely (off the plane or line) and rare to matter: rebuild.
    bool stays = false;
    if (dimension_ == 2) {
      std::size_t t = 0;
      while (tds_.tet[4 * t] >= kFree || std::find(&tds_.tet[4 * t], &tds_.tet[4 * t] + 4, kInfinite) != &tds_.tet[4 * t] + 4) ++t;
      const double* q[3];
      int m = 0;
      for (int i = 0; i < 4; ++i)
        if (tds_.tet[4 * t + i] != kApex) q[m++] = point(tds_.tet[4 * t + i]);
      stays = orient3d(q[0], q[1], q[2], xyz) == 0;
    }
    if (!stays) {
      rebuild();
      return;
    }
  }
  // An equal vertex with a larger id gives way to this one: the smallest id represents.
  // (Weighted, only one of equal weight: the power test decides between the others.)
  const Location3 at = locate(xyz[0], xyz[1], xyz[2]);
  if (at.kind == LocationKind::on_vertex && (!weighted() || weights_[at.vertices[0]] == weights_[id])) {
    const std::uint32_t w = at.vertices[0];
    if (w > id) rename_vertex(w, id);
    else vertex_of_input_[id] = w;
    return;
  }
  insert_vertices(std::span<const std::uint32_t>(&id, 1));
}

}  // namespace tessera
