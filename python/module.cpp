// tessera._tessera: the C++ side of the Python module. Two classes, Triangulation2 and
// Triangulation3, hold a Delaunay2 / Delaunay3 and hand out numpy arrays over the library's
// own vectors (a capsule keeps the vector alive, no copy); python/tessera/__init__.py builds
// the scipy-shaped classes on them.
//
// Every call that touches the triangulation releases the GIL and takes the object's mutex,
// so Python threads may share an object and build or query different ones in parallel.
// Index arrays are the library's uint32 vectors seen as int32: kNone (0xFFFFFFFF) reads as
// -1, scipy's "none", and ids stay below Delaunay2::kMaxPoints, Delaunay3::kMaxPoints < 2^31.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/voronoi3.hpp"
#include "tessera/error.hpp"
#include "tessera/predicates.hpp"
#include "tessera/proximity.hpp"
#include "tessera/voronoi2.hpp"
#include "tessera/range.hpp"
#include "tessera/spatial_sort.hpp"
#include "tessera/voronoi2.hpp"

namespace py = pybind11;

namespace tessera::python {
namespace {

using Index = std::uint32_t;
using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;

void make_read_only(py::array& a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
}

// A numpy array over memory that `owner` keeps alive (a shared_ptr to a vector or to a
// library object): the array holds a copy of the shared_ptr in a capsule.
template <class Owner>
py::array view(std::shared_ptr<Owner> owner, const void* data, const py::dtype& dtype,
               std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides = {},
               bool writeable = false) {
  auto* holder = new std::shared_ptr<Owner>(std::move(owner));
  py::capsule base(holder, [](void* p) { delete static_cast<std::shared_ptr<Owner>*>(p); });
  py::array a(dtype, std::move(shape), std::move(strides), data, base);
  if (!writeable) make_read_only(a);
  return a;
}

// A numpy array that takes over a vector. uint32 vectors are seen as int32 (see above).
template <class T>
py::array adopt(std::vector<T>&& v, std::vector<py::ssize_t> shape, bool writeable = true) {
  auto owner = std::make_shared<std::vector<T>>(std::move(v));
  const void* data = owner->data();
  using Element = std::conditional_t<std::is_same_v<T, std::uint32_t>, std::int32_t, T>;
  return view(std::move(owner), data, py::dtype::of<Element>(), std::move(shape), {}, writeable);
}
template <class T, class A>
py::array share(const std::shared_ptr<const std::vector<T, A>>& v, std::vector<py::ssize_t> shape) {
  using Element = std::conditional_t<std::is_same_v<T, std::uint32_t>, std::int32_t, T>;
  return view(v, v->data(), py::dtype::of<Element>(), std::move(shape));
}

py::ssize_t ssize(std::size_t n) { return static_cast<py::ssize_t>(n); }

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// The coordinates of an (n, d) array, checked: ValueError naming the offending entry.
// Points must be finite and within the kernel's range together (Check::points), queries
// finite (each is checked against the triangulation's points when used); Check::shape
// leaves the values to the library, which checks them too (see Triangulation2()).
enum class Check { shape, points, queries };
std::span<const double> coordinates_of(const Points& a, const char* name, Check check, int d) {
  if (a.ndim() != 2 || a.shape(1) != d)
    throw py::value_error(std::string(name) + " must have shape (n, " + std::to_string(d) + "), got " +
                          shape_text(a));
  const std::span<const double> xy(a.data(), static_cast<std::size_t>(a.size()));
  const auto dim = static_cast<std::size_t>(d);
  std::optional<RangeIssue> issue;
  if (check == Check::points) {
    issue = find_range_issue(xy, d);
  } else if (check == Check::queries) {
    for (std::size_t k = 0; k < xy.size() && !issue; ++k)
      if (!std::isfinite(xy[k])) {
        issue = find_range_issue(xy.subspan(k, 1), d);
        issue->index = k;
      }
  }
  if (issue)
    throw py::value_error(std::string(name) + "[" + std::to_string(issue->index / dim) + ", " +
                          std::to_string(issue->index % dim) + "]: " + issue->message);
  return xy;
}
std::span<const double> xy_of(const Points& a, const char* name, Check check) {
  return coordinates_of(a, name, check, 2);
}

Delaunay2Algorithm algorithm_of(const std::string& name) {
  if (name == "incremental") return Delaunay2Algorithm::incremental;
  if (name == "lawson_flip") return Delaunay2Algorithm::lawson_flip;
  if (name == "divide_and_conquer") return Delaunay2Algorithm::divide_and_conquer;
  if (name == "lifting_map") return Delaunay2Algorithm::lifting_map;
  throw py::value_error("unknown algorithm '" + name +
                        "' (incremental, lawson_flip, divide_and_conquer, lifting_map)");
}

Index checked_id(py::ssize_t i, std::size_t n, const char* what) {
  if (i < 0 || static_cast<std::size_t>(i) >= n)
    throw py::value_error("no point " + std::to_string(i) + " to " + what + " (there are " +
                          std::to_string(n) + " points)");
  return static_cast<Index>(i);
}

// Advises the kernel to back a vector's capacity with transparent huge pages, before its
// first write: at 10^6 points the arrays below are 24 MB each, and their first-touch page
// faults cost as much as filling them (src/kernel/huge_pages.hpp, which is private).
template <class Vector>
void advise_huge_pages(const Vector& v) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t bytes = v.capacity() * sizeof(typename Vector::value_type);
  if (bytes < (std::uintptr_t{4} << 20)) return;
  const std::uintptr_t first = (begin + kPage - 1) & ~(kPage - 1), last = (begin + bytes) & ~(kPage - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)v;
#endif
}

// A vector whose resize leaves the elements uninitialised: the arrays below are written
// once, and zeroing them first would touch 50 MB more at 10^6 points.
template <class T>
struct NoInit : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = NoInit<U>;
  };
  NoInit() = default;
  template <class U>
  NoInit(const NoInit<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using Buffer = std::vector<Index, NoInit<Index>>;

// Delaunay2::triangles() and neighbors() in two passes over the raw storage instead of
// three, into huge pages: the same arrays, in the same order (finite slots in order).
std::pair<Buffer, Buffer> finite_triangles(const Delaunay2& dt) {
  Buffer rank;
  rank.reserve(dt.tds().slot_count());
  advise_huge_pages(rank);
  rank.resize(dt.tds().slot_count());
  const std::size_t count = dt.tds().rank_finite(rank);
  Buffer tri, nbr;
  tri.reserve(3 * count);
  nbr.reserve(3 * count);
  advise_huge_pages(tri);
  advise_huge_pages(nbr);
  tri.resize(3 * count);
  nbr.resize(3 * count);
  dt.tds().write_finite(rank, tri, nbr);
  return {std::move(tri), std::move(nbr)};
}

// scipy's `coplanar` rows for the merged duplicates: [duplicate input index, a simplex of
// the vertex it merged onto, that vertex].
std::vector<Index> coplanar_rows(std::span<const Index> vertex_of_input, const std::vector<Index>& vertex_to_simplex) {
  std::vector<Index> out;
  for (std::size_t i = 0; i < vertex_of_input.size(); ++i)
    if (vertex_of_input[i] != kNone && vertex_of_input[i] != i) {
      out.push_back(static_cast<Index>(i));
      out.push_back(vertex_to_simplex[vertex_of_input[i]]);
      out.push_back(vertex_of_input[i]);
    }
  return out;
}

class Triangulation2 {
public:
  // The library checks the points (one pass, not two): its InputError is then redone here
  // to name the entry as numpy indexes it.
  Triangulation2(const Points& points, std::uint64_t seed, const std::string& algorithm, unsigned threads) {
    const auto xy = xy_of(points, "points", Check::shape);
    const Delaunay2Options options{.seed = seed, .algorithm = algorithm_of(algorithm), .threads = threads};
    try {
      locked([&] { dt_ = Delaunay2(xy, options); });
    } catch (const InputError&) {
      xy_of(points, "points", Check::points);
      throw;
    }
  }

  // ---- the arrays of the triangulation (cached until the next change)
  py::array points() {
    auto p = locked([&] {
      if (!points_) points_ = std::make_shared<const std::vector<double>>(dt_.points().begin(), dt_.points().end());
      return points_;
    });
    return share(p, {ssize(p->size() / 2), 2});
  }
  py::array simplices() {
    auto a = arrays(false);
    return share(a.tri, {ssize(a.tri->size() / 3), 3});
  }
  py::array neighbors() {
    auto a = arrays(false);
    return share(a.nbr, {ssize(a.nbr->size() / 3), 3});
  }
  py::array vertex_to_simplex() {
    auto a = arrays();
    return share(a.v2t, {ssize(a.v2t->size())});
  }
  py::array vertex_of_input() {
    auto v = locked([&] { return std::vector<Index>(dt_.vertex_of_input().begin(), dt_.vertex_of_input().end()); });
    return adopt(std::move(v), {ssize(v.size())});
  }
  // The hull as a counter-clockwise cycle; with extreme_only, without the points in the
  // interior of hull edges (scipy's ConvexHull.vertices).
  py::array hull(bool extreme_only) {
    auto h = locked([&] {
      std::vector<Index> cycle = dt_.hull();
      if (!extreme_only || cycle.size() < 2) return cycle;
      if (dt_.dimension() < 2) return std::vector<Index>{cycle.front(), cycle.back()};
      const double* p = dt_.points().data();
      std::vector<Index> out;
      const std::size_t m = cycle.size();
      for (std::size_t k = 0; k < m; ++k) {
        const Index a = cycle[(k + m - 1) % m], b = cycle[k], c = cycle[(k + 1) % m];
        if (orient2d(p + 2 * std::size_t{a}, p + 2 * std::size_t{b}, p + 2 * std::size_t{c}) != 0)
          out.push_back(b);
      }
      return out;
    });
    return adopt(std::move(h), {ssize(h.size())});
  }
  // Hull edges of the triangulation, (k, 2), counter-clockwise (scipy's convex_hull).
  py::array convex_hull() {
    auto edges = locked([&] {
      std::vector<Index> out;
      if (dt_.dimension() < 2) return out;
      const std::vector<Index> cycle = dt_.hull();
      for (std::size_t k = 0; k < cycle.size(); ++k) {
        out.push_back(cycle[k]);
        out.push_back(cycle[(k + 1) % cycle.size()]);
      }
      return out;
    });
    return adopt(std::move(edges), {ssize(edges.size() / 2), 2});
  }
  py::array coplanar() {
    auto rows = locked([&] { return coplanar_rows(dt_.vertex_of_input(), *ensure_arrays(true).v2t); });
    return adopt(std::move(rows), {ssize(rows.size() / 3), 3});
  }
  // scipy's (indptr, indices): the Delaunay neighbours of vertex k are
  // indices[indptr[k]:indptr[k + 1]] (none for merged duplicates and removed points).
  py::tuple vertex_neighbor_vertices() {
    std::vector<Index> indptr, indices;
    locked([&] {
      const Arrays a = ensure_arrays(true);
      const std::size_t n = dt_.input_size();
      std::vector<std::pair<Index, Index>> edges;
      if (dt_.dimension() == 1) {
        const std::vector<Index> chain = dt_.hull();
        for (std::size_t k = 0; k + 1 < chain.size(); ++k) edges.emplace_back(chain[k], chain[k + 1]);
      }
      const auto& tri = *a.tri;
      const auto& nbr = *a.nbr;
      indptr.assign(n + 1, 0);
      auto for_each_edge = [&](auto&& f) {
        for (const auto& [u, w] : edges) f(u, w);
        for (std::size_t t = 0; t < tri.size() / 3; ++t)
          for (std::size_t i = 0; i < 3; ++i)
            if (nbr[3 * t + i] == kNone || t < nbr[3 * t + i])
              f(tri[3 * t + (i + 1) % 3], tri[3 * t + (i + 2) % 3]);
      };
      for_each_edge([&](Index u, Index w) {
        ++indptr[u + 1];
        ++indptr[w + 1];
      });
      for (std::size_t k = 0; k < n; ++k) indptr[k + 1] += indptr[k];
      indices.resize(indptr[n]);
      std::vector<Index> fill(indptr.begin(), indptr.end() - 1);
      for_each_edge([&](Index u, Index w) {
        indices[fill[u]++] = w;
        indices[fill[w]++] = u;
      });
    });
    const auto n = ssize(indptr.size()), m = ssize(indices.size());
    return py::make_tuple(adopt(std::move(indptr), {n}), adopt(std::move(indices), {m}));
  }

  // ---- queries, vectorised over (m, 2) arrays; each walk starts at the previous answer
  // A visibility walk over the finite triangles with exact orientations, from the previous
  // answer, the queries taken in Hilbert order so that consecutive ones are close. (Not
  // Delaunay2::locate: its hint is used only once the triangulation is dynamic, and every
  // other walk starts from one place.) In a Delaunay triangulation the walk cannot cycle,
  // whichever crossing edge it takes (Edelsbrunner's acyclicity theorem); the step cap
  // only guards against a bug, by falling back on locate.
  py::array find_simplex(const Points& xi) {
    const auto q = xy_of(xi, "xi", Check::queries);
    const std::size_t m = q.size() / 2;
    std::vector<Index> out(m, kNone);
    locked([&] {
      const Arrays a = ensure_arrays(true);
      if (a.tri->empty()) {
        for (std::size_t k = 0; k < m; ++k) check_query(a, q.data() + 2 * k, k);
        return;
      }
      std::vector<Index> order;
      if (m > 16) {
        order = hilbert_order_2d(q);
      } else {
        order.resize(m);
        std::iota(order.begin(), order.end(), Index{0});
      }
      const double* xy = dt_.points().data();
      const auto& tri = *a.tri;
      const auto& nbr = *a.nbr;
      const std::size_t cap = 4 * tri.size() + 64;
      Index t = 0;
      for (const Index k : order) {
        const double* p = q.data() + 2 * std::size_t{k};
        check_query(a, p, k);
        Index at = t;
        for (std::size_t steps = 0;; ++steps) {
          if (steps > cap) {
            at = locate_with_library(a, p, k);
            break;
          }
          const Index* c = &tri[3 * std::size_t{at}];
          std::size_t i = 0;
          while (i < 3 && orient2d(xy + 2 * std::size_t{c[(i + 1) % 3]}, xy + 2 * std::size_t{c[(i + 2) % 3]}, p) >= 0) ++i;
          if (i == 3) break;                        // in the closed triangle
          at = nbr[3 * std::size_t{at} + i];
          if (at == kNone) break;                   // beyond a hull edge: outside the hull
        }
        out[k] = at;
        if (at != kNone) t = at;
      }
    });
    return adopt(std::move(out), {ssize(m)});
  }
  py::array nearest_vertex(const Points& xi) {
    const auto q = xy_of(xi, "xi", Check::queries);
    std::vector<Index> out(q.size() / 2, kNone);
    locked([&] {
      Index hint = kNone;  // in Hilbert order each walk starts near the previous answer
      for (const std::uint32_t k : hilbert_order_2d(q))
        hint = out[k] = query(k, [&] { return dt_.nearest_vertex(q[2 * k], q[2 * k + 1], hint); });
    });
    return adopt(std::move(out), {ssize(q.size() / 2)});
  }
  // (m, k): nearest first, -1 where there are fewer than k vertices.
  py::array nearest_vertices(const Points& xi, py::ssize_t k) {
    const auto q = xy_of(xi, "xi", Check::queries);
    if (k < 0) throw py::value_error("k must be >= 0, got " + std::to_string(k));
    const auto kk = static_cast<std::size_t>(k);
    std::vector<Index> out(q.size() / 2 * kk, kNone);
    locked([&] {
      Index hint = kNone;
      for (const std::uint32_t j : hilbert_order_2d(q)) {
        const std::vector<Index> near = query(j, [&] { return dt_.nearest_vertices(q[2 * j], q[2 * j + 1], kk, hint); });
        if (!near.empty()) hint = near.front();
        std::copy(near.begin(), near.end(), out.begin() + static_cast<std::ptrdiff_t>(j * kk));
      }
    });
    return adopt(std::move(out), {ssize(q.size() / 2), k});
  }

  // ---- changes
  Index insert(const Points& points) {
    const auto xy = xy_of(points, "points", Check::shape);
    try {
      return locked([&] {
        changed();
        return dt_.insert(xy);
      });
    } catch (const InputError&) {
      xy_of(points, "points", Check::points);  // the new points alone; else the library's message
      throw;
    }
  }
  void remove(py::ssize_t i) {
    locked([&] {
      const Index id = checked_id(i, dt_.input_size(), "remove");
      changed();
      dt_.remove(id);
    });
  }
  void move(py::ssize_t i, double x, double y) {
    locked([&] {
      const Index id = checked_id(i, dt_.input_size(), "move");
      changed();
      dt_.move(id, x, y);
    });
  }

  std::vector<std::string> validate() {
    return locked([&] { return tessera::validate(dt_).problems; });
  }
  int dimension() {
    return locked([&] { return dt_.dimension(); });
  }
  std::size_t npoints() {
    return locked([&] { return dt_.input_size(); });
  }
  std::size_t vertex_count() {
    return locked([&] { return dt_.vertex_count(); });
  }

  // ---- the Voronoi diagram
  // vertices (f, 2): the circumcentre of simplex t is row t; ridge_points, ridge_vertices
  // (e, 2) and ridge_directions (e, 2, unit vectors of rays and lines) are strided views of
  // the library's edge records.
  py::dict voronoi() {
    auto vd = std::make_shared<Voronoi2>();
    locked([&] { *vd = Voronoi2(dt_); });
    const auto vertices = vd->vertices();
    const auto edges = vd->edges();
    const auto e = ssize(edges.size());
    const py::ssize_t stride = sizeof(VoronoiEdge2);
    const auto* base = edges.data();
    const auto index = py::dtype::of<std::int32_t>();
    py::dict out;
    out["vertices"] = view(vd, vertices.data(), py::dtype::of<double>(), {ssize(vertices.size() / 2), 2});
    out["ridge_points"] = view(vd, base ? base->site : nullptr, index, {e, 2}, {stride, py::ssize_t{sizeof(Index)}});
    out["ridge_vertices"] = view(vd, base ? base->vertex : nullptr, index, {e, 2}, {stride, py::ssize_t{sizeof(Index)}});
    out["ridge_directions"] = view(vd, base ? base->direction : nullptr, py::dtype::of<double>(), {e, 2},
                                   {stride, py::ssize_t{sizeof(double)}});
    return out;
  }
  // The Voronoi region of every input point as a counter-clockwise list of Voronoi vertex
  // (simplex) indices, -1 standing for the two rays of an unbounded one (scipy's regions, a
  // list of lists). Merged duplicates and removed points have an empty one.
  py::list regions() {
    std::vector<Index> offsets, indices;
    locked([&] {
      const Arrays a = ensure_arrays(true);
      const std::size_t n = dt_.input_size();
      const auto voi = dt_.vertex_of_input();
      offsets.assign(n + 1, 0);
      if (dt_.dimension() < 2) {
        for (std::size_t v = 0; v < n; ++v) offsets[v + 1] = offsets[v] + (voi[v] == v);
        indices.assign(offsets[n], kNone);
        return;
      }
      const auto& tri = *a.tri;
      const auto& nbr = *a.nbr;
      // Sizes: a vertex's triangles, and one -1 on the hull.
      std::vector<std::uint8_t> on_hull(n, 0);
      for (std::size_t t = 0; t < tri.size() / 3; ++t)
        for (std::size_t i = 0; i < 3; ++i) {
          ++offsets[tri[3 * t + i] + 1];
          if (nbr[3 * t + i] == kNone) on_hull[tri[3 * t + (i + 1) % 3]] = 1;
        }
      for (std::size_t v = 0; v < n; ++v) offsets[v + 1] += offsets[v] + on_hull[v];
      indices.resize(offsets[n]);
      // Each vertex from its first triangle in storage order (good locality: the triangles
      // were made in spatial order), turning clockwise to the hull, then counter-clockwise.
      std::vector<std::uint8_t> done(n, 0);
      auto position = [&](Index t, Index v) -> std::size_t {
        const Index* c = &tri[3 * std::size_t{t}];
        return c[0] == v ? 0 : c[1] == v ? 1 : 2;
      };
      for (std::size_t s = 0; s < tri.size() / 3; ++s)
        for (std::size_t i = 0; i < 3; ++i) {
          const Index v = tri[3 * s + i];
          if (done[v]) continue;
          done[v] = 1;
          const auto start = static_cast<Index>(s);
          Index t = start, first = start;
          if (on_hull[v])
            while (t != kNone) {
              first = t;
              t = nbr[3 * std::size_t{t} + (position(t, v) + 2) % 3];
            }
          Index* out = &indices[offsets[v]];
          t = first;
          do {
            *out++ = t;
            t = nbr[3 * std::size_t{t} + (position(t, v) + 1) % 3];
          } while (t != kNone && t != first);
          if (on_hull[v]) *out = kNone;
        }
    });
    const std::size_t n = offsets.size() - 1;
    py::list out(n);
    for (std::size_t v = 0; v < n; ++v) {
      py::list region(offsets[v + 1] - offsets[v]);
      for (Index k = offsets[v]; k < offsets[v + 1]; ++k)
        PyList_SET_ITEM(region.ptr(), k - offsets[v], PyLong_FromLong(static_cast<std::int32_t>(indices[k])));
      PyList_SET_ITEM(out.ptr(), static_cast<py::ssize_t>(v), region.release().ptr());
    }
    return out;
  }
  // Cells clipped to a box (4 values) or to a convex polygon ((k, 2), counter-clockwise).
  py::dict clip(const Points& region) {
    ClippedCells2 cells;
    if (region.ndim() == 1 && region.shape(0) == 4) {
      const double* b = region.data();
      locked([&] { cells = clip_cells(dt_, b[0], b[1], b[2], b[3]); });
    } else if (region.ndim() == 2 && region.shape(1) == 2) {
      const std::span<const double> polygon(region.data(), static_cast<std::size_t>(region.size()));
      locked([&] { cells = clip_cells(dt_, polygon); });
    } else {
      throw py::value_error("clip must be a box (xmin, ymin, xmax, ymax) or a convex polygon of shape (k, 2), got shape " +
                            shape_text(region));
    }
    const auto n = ssize(cells.size());
    py::dict out;
    out["xy"] = adopt(std::move(cells.xy), {ssize(cells.xy.size() / 2), 2});
    out["offsets"] = adopt(std::move(cells.offsets), {n + 1});
    out["areas"] = adopt(std::move(cells.area), {n});
    out["centroids"] = adopt(std::move(cells.centroid), {n, 2});
    out["neighbor_offsets"] = adopt(std::move(cells.neighbor_offsets), {n + 1});
    out["neighbors"] = adopt(std::move(cells.neighbors), {ssize(cells.neighbors.size())});
    out["representative"] = adopt(std::move(cells.representative), {n});
    return out;
  }

private:
  struct Arrays {
    std::shared_ptr<const Buffer> tri, nbr;
    std::shared_ptr<const std::vector<Index>> v2t;
    double smallest = 0.0, largest = 0.0;
  };

  // Runs f without the GIL, holding this object's mutex.
  template <class F>
  std::invoke_result_t<F&> locked(F&& f) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> guard(mutex_);
    return f();
  }
  // A query for row k of xi: a point out of range next to the triangulation's is named.
  template <class F>
  static std::invoke_result_t<F&> query(std::size_t k, F&& f) {
    try {
      return f();
    } catch (const InputError& e) {
      throw py::value_error("xi[" + std::to_string(k) + "]: " + e.what());
    }
  }
  // ValueError unless query k is within the kernel's range together with the points.
  static void check_query(const Arrays& a, const double* p, std::size_t k) {
    const double probe[4] = {p[0], p[1], a.smallest, a.largest};
    if (auto issue = find_range_issue(std::span<const double>(probe, 4), 2))
      throw py::value_error("xi[" + std::to_string(k) + "]: " + issue->message +
                            " (together with the triangulation's points)");
  }
  Index locate_with_library(const Arrays& a, const double* p, std::size_t k) const {
    const Location2 at = query(k, [&] { return dt_.locate(p[0], p[1]); });
    switch (at.kind) {
      case LocationKind::on_vertex: return (*a.v2t)[at.vertices[0]];
      case LocationKind::on_edge:
      case LocationKind::in_triangle: return triangle_with(a, at.vertices[0], at.vertices[1]);
      default: return kNone;
    }
  }
  // Finite triangles, their neighbours and a triangle per vertex, made once per state.
  // Without `complete`, v2t and the magnitudes may be missing.
  Arrays arrays(bool complete = true) {
    return locked([&] { return ensure_arrays(complete); });
  }
  // The same with the mutex held: for the calls that also read dt_, so that both are of
  // one state even while another thread changes the triangulation.
  Arrays ensure_arrays(bool complete) {
    if (!arrays_.tri) {
      auto [tri, nbr] = finite_triangles(dt_);
      arrays_.tri = std::make_shared<const Buffer>(std::move(tri));
      arrays_.nbr = std::make_shared<const Buffer>(std::move(nbr));
    }
    if (complete && !arrays_.v2t) {
      arrays_.v2t = std::make_shared<const std::vector<Index>>(dt_.vertex_triangle());
      // The nonzero magnitudes of the points, for the range check of queries.
      arrays_.smallest = arrays_.largest = 0.0;
      for (const double x : dt_.points()) {
        const double m = std::abs(x);
        if (m == 0.0) continue;
        if (arrays_.smallest == 0.0 || m < arrays_.smallest) arrays_.smallest = m;
        arrays_.largest = std::max(arrays_.largest, m);
      }
    }
    return arrays_;
  }
  void changed() {
    arrays_ = {};
    points_.reset();
  }
  // A finite triangle with vertices a and b, found by turning around a from its triangle.
  static Index triangle_with(const Arrays& a, Index u, Index w) {
    const auto& tri = *a.tri;
    const auto& nbr = *a.nbr;
    const Index start = (*a.v2t)[u];
    if (start == kNone) return kNone;
    for (std::size_t turn = 1; turn <= 2; ++turn) {  // counter-clockwise, then clockwise
      Index t = start;
      do {
        const Index* c = &tri[3 * std::size_t{t}];
        const std::size_t i = c[0] == u ? 0 : c[1] == u ? 1 : 2;
        if (w == kNone || c[(i + 1) % 3] == w || c[(i + 2) % 3] == w) return t;
        t = nbr[3 * std::size_t{t} + (i + turn) % 3];
      } while (t != kNone && t != start);
      if (t == start) break;
    }
    return kNone;
  }

  std::mutex mutex_;
  Delaunay2 dt_;
  Arrays arrays_;
  std::shared_ptr<const std::vector<double>> points_;
};

// ---- 3D

// A Delaunay3's finite cells as simplices with their neighbours (across the facet opposite
// each vertex, kNone on the hull), in two passes over the raw storage, into huge pages:
// dimension 3, the tetrahedra as Delaunay3::tetrahedra() lists them (positively oriented);
// dimension 2, the planar triangles, each cone cell without its apex, counter-clockwise in
// the projection normal to plane_axis() (as Delaunay3::triangles() lists them); else none.
struct Simplices3 {
  Buffer cells, nbr;
  std::size_t width = 0;  // 4, 3, or 0 (no simplices)
};
Simplices3 finite_simplices(const Delaunay3& dt) {
  Simplices3 out;
  if (dt.dimension() < 2) return out;
  const Tds3& tds = dt.tds();
  const std::size_t w = dt.dimension() == 3 ? 4 : 3;
  out.width = w;
  Buffer rank;
  rank.reserve(tds.slot_count());
  advise_huge_pages(rank);
  rank.resize(tds.slot_count());
  const std::size_t count = tds.rank_finite(rank);
  out.cells.reserve(w * count);
  out.nbr.reserve(w * count);
  advise_huge_pages(out.cells);
  advise_huge_pages(out.nbr);
  out.cells.resize(w * count);
  out.nbr.resize(w * count);
  if (w == 4) {
    tds.write_finite(rank, out.cells, out.nbr);
    return out;
  }
  tds.for_each_finite_cell([&](std::uint32_t t) {
    const std::size_t f = rank[t];
    const auto corners = dt.planar_corners(t);
    for (std::size_t j = 0; j < 3; ++j) {
      out.cells[3 * f + j] = tds.vertex(t, corners[j]);
      // The cone across facet corners[j] shares the apex and the planar edge opposite.
      out.nbr[3 * f + j] = rank[tds.neighbor(t, corners[j])];
    }
  });
  return out;
}

class Triangulation3 {
public:
  // As Triangulation2(): the library checks the points, the error is then redone here to
  // name the entry.
  Triangulation3(const Points& points, std::uint64_t seed, unsigned threads) {
    const auto xyz = coordinates_of(points, "points", Check::shape, 3);
    const Delaunay3Options options{.seed = seed, .threads = threads};
    try {
      locked([&] { dt_ = Delaunay3(xyz, options); });
    } catch (const InputError&) {
      coordinates_of(points, "points", Check::points, 3);
      throw;
    }
  }

  // ---- the arrays of the triangulation (cached until the next change)
  py::array points() {
    auto p = locked([&] {
      if (!points_) points_ = std::make_shared<const std::vector<double>>(dt_.points().begin(), dt_.points().end());
      return points_;
    });
    return share(p, {ssize(p->size() / 3), 3});
  }
  // (nsimplex, 4) tetrahedra in dimension 3, (ntriangles, 3) planar triangles in dimension
  // 2, (0, 4) below.
  py::array simplices() {
    auto a = arrays(false);
    const std::size_t w = a.width ? a.width : 4;
    return share(a.cells, {ssize(a.cells->size() / w), ssize(w)});
  }
  py::array neighbors() {
    auto a = arrays(false);
    const std::size_t w = a.width ? a.width : 4;
    return share(a.nbr, {ssize(a.nbr->size() / w), ssize(w)});
  }
  py::array vertex_to_simplex() {
    auto a = arrays(true);
    return share(a.v2s, {ssize(a.v2s->size())});
  }
  py::array vertex_of_input() {
    auto v = locked([&] { return std::vector<Index>(dt_.vertex_of_input().begin(), dt_.vertex_of_input().end()); });
    return adopt(std::move(v), {ssize(v.size())});
  }
  // Dimension 3: the hull triangles, (k, 3), counter-clockwise seen from outside (outward
  // normals). Dimension 2: the planar hull edges, (k, 2), counter-clockwise in the
  // projection normal to plane_axis(). Below: (0, 3).
  py::array convex_hull() {
    std::size_t width = 3;
    auto facets = locked([&] {
      if (dt_.dimension() == 3) return dt_.hull();
      std::vector<Index> out;
      if (dt_.dimension() != 2) return out;
      width = 2;
      const Arrays a = ensure_arrays(false);
      planar_hull_edges(a, [&](Index u, Index w) {
        out.push_back(u);
        out.push_back(w);
      });
      return out;
    });
    return adopt(std::move(facets), {ssize(facets.size() / width), ssize(width)});
  }
  // The hull's vertices in input order; with extreme_only, only the corners of the hull
  // polytope (no points inside a hull facet or edge: scipy's ConvexHull.vertices).
  py::array hull(bool extreme_only) {
    auto h = locked([&] {
      std::vector<Index> out;
      const int dim = dt_.dimension();
      if (dim < 0) return out;
      if (dim < 2) {
        const auto chain = dt_.chain();
        out.push_back(chain.front());
        if (chain.size() > 1) out.push_back(chain.back());
        std::sort(out.begin(), out.end());
        return out;
      }
      const std::size_t n = dt_.input_size();
      if (dim == 2) {
        const Arrays a = ensure_arrays(false);
        std::vector<Index> next(n, kNone), prev(n, kNone);
        planar_hull_edges(a, [&](Index u, Index w) {
          next[u] = w;
          prev[w] = u;
        });
        for (std::size_t v = 0; v < n; ++v)
          if (next[v] != kNone &&
              (!extreme_only || orient2d_projected(dt_.point(prev[v]), dt_.point(static_cast<Index>(v)),
                                                 dt_.point(next[v]), dt_.plane_axis()) != 0))
            out.push_back(static_cast<Index>(v));
        return out;
      }
      const std::vector<Index> tri = dt_.hull();
      // The hull triangles of each vertex.
      std::vector<Index> offsets(n + 1, 0);
      for (const Index v : tri) ++offsets[v + 1];
      for (std::size_t v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
      std::vector<Index> of(tri.size()), fill(offsets.begin(), offsets.end() - 1);
      for (std::size_t k = 0; k < tri.size(); ++k) of[fill[tri[k]]++] = static_cast<Index>(k / 3);
      auto coplanar = [&](Index s, Index t) {
        const double* a = dt_.point(tri[3 * std::size_t{s}]);
        const double* b = dt_.point(tri[3 * std::size_t{s} + 1]);
        const double* c = dt_.point(tri[3 * std::size_t{s} + 2]);
        for (std::size_t i = 0; i < 3; ++i)
          if (orient3d(a, b, c, dt_.point(tri[3 * std::size_t{t} + i])) != 0) return false;
        return true;
      };
      for (std::size_t v = 0; v < n; ++v) {
        if (offsets[v] == offsets[v + 1]) continue;
        bool extreme = !extreme_only;
        // A corner of the polytope iff its hull triangles lie in three or more planes (a
        // point inside a facet has one, inside an edge two; three facets through a point
        // of a convex polytope never share a line).
        const Index first = of[offsets[v]];
        Index second = kNone;
        for (Index k = offsets[v] + 1; k < offsets[v + 1] && !extreme; ++k) {
          const Index t = of[k];
          if (coplanar(first, t)) continue;
          if (second == kNone) second = t;
          else if (!coplanar(second, t)) extreme = true;
        }
        if (extreme) out.push_back(static_cast<Index>(v));
      }
      return out;
    });
    return adopt(std::move(h), {ssize(h.size())});
  }
  py::array coplanar() {
    auto rows = locked([&] { return coplanar_rows(dt_.vertex_of_input(), *ensure_arrays(true).v2s); });
    return adopt(std::move(rows), {ssize(rows.size() / 3), 3});
  }
  // scipy's (indptr, indices): the Delaunay neighbours of vertex k are
  // indices[indptr[k]:indptr[k + 1]] (none for merged duplicates).
  py::tuple vertex_neighbor_vertices() {
    std::vector<Index> indptr, indices;
    locked([&] {
      const Arrays a = ensure_star();
      const std::size_t n = dt_.input_size();
      indptr.assign(n + 1, 0);
      if (dt_.dimension() < 2) {
        const auto chain = dt_.chain();
        std::vector<Index> before(n, kNone), after(n, kNone);
        for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
          after[chain[k]] = chain[k + 1];
          before[chain[k + 1]] = chain[k];
        }
        for (std::size_t v = 0; v < n; ++v) {
          if (before[v] != kNone) indices.push_back(before[v]);
          if (after[v] != kNone) indices.push_back(after[v]);
          indptr[v + 1] = static_cast<Index>(indices.size());
        }
        return;
      }
      // Per vertex, the other vertices of its simplices, each once.
      const std::size_t w = a.width;
      const auto& cells = *a.cells;
      std::vector<Index> mark(n, kNone);
      indices.reserve(2 * cells.size());
      for (std::size_t v = 0; v < n; ++v) {
        for (Index k = (*a.star_offsets)[v]; k < (*a.star_offsets)[v + 1]; ++k) {
          const Index* c = &cells[w * std::size_t{(*a.star)[k]}];
          for (std::size_t i = 0; i < w; ++i)
            if (c[i] != v && mark[c[i]] != v) {
              mark[c[i]] = static_cast<Index>(v);
              indices.push_back(c[i]);
            }
        }
        indptr[v + 1] = static_cast<Index>(indices.size());
      }
    });
    const auto n = ssize(indptr.size()), m = ssize(indices.size());
    return py::make_tuple(adopt(std::move(indptr), {n}), adopt(std::move(indices), {m}));
  }

  // ---- queries, vectorised over (m, 3) arrays
  // Dimension 3: a visibility walk over the exported tetrahedra with exact orientations,
  // from the previous answer, the queries taken in Hilbert order (as Triangulation2 does:
  // Delaunay3::locate starts every walk at one place, its hint is not used yet). A step
  // crosses a facet whose plane strictly separates the cell from the query; in a Delaunay
  // triangulation such a walk cannot cycle (Edelsbrunner's acyclicity theorem, any
  // dimension), and the step cap only guards against a bug, by falling back on locate.
  // Dimension 2 (planar triangles): Delaunay3::locate. Either way -1 outside the hull, off
  // the plane of coplanar input, and when there are no simplices.
  py::array find_simplex(const Points& xi) {
    const auto q = coordinates_of(xi, "xi", Check::queries, 3);
    const std::size_t m = q.size() / 3;
    std::vector<Index> out(m, kNone);
    locked([&] {
      const Arrays a = ensure_arrays(true);
      if (a.width != 4) {
        for (std::size_t k = 0; k < m; ++k) out[k] = locate_with_library(q.data() + 3 * k, k);
        return;
      }
      std::vector<Index> order;
      if (m > 16) {
        order = hilbert_order_3d(q);
      } else {
        order.resize(m);
        std::iota(order.begin(), order.end(), Index{0});
      }
      const auto& cells = *a.cells;
      const auto& nbr = *a.nbr;
      const std::size_t cap = cells.size() + 64;
      Index t = 0;
      for (const Index k : order) {
        const double* p = q.data() + 3 * std::size_t{k};
        check_query(a, p, k);
        Index at = t;
        for (std::size_t steps = 0;; ++steps) {
          if (steps > cap) {
            at = locate_with_library(p, k);
            break;
          }
          const Index* c = &cells[4 * std::size_t{at}];
          const double* r[4] = {dt_.point(c[0]), dt_.point(c[1]), dt_.point(c[2]), dt_.point(c[3])};
          std::size_t i = 0;
          for (; i < 4; ++i) {
            const double* saved = r[i];
            r[i] = p;  // negative: p strictly beyond facet i
            const int side = orient3d(r[0], r[1], r[2], r[3]);
            r[i] = saved;
            if (side < 0) break;
          }
          if (i == 4) break;                        // in the closed tetrahedron
          at = nbr[4 * std::size_t{at} + i];
          if (at == kNone) break;                   // beyond a hull triangle: outside the hull
        }
        out[k] = at;
        if (at != kNone) t = at;
      }
    });
    return adopt(std::move(out), {ssize(m)});
  }
  py::array nearest_vertex(const Points& xi) {
    const auto q = coordinates_of(xi, "xi", Check::queries, 3);
    std::vector<Index> out(q.size() / 3, kNone);
    locked([&] {
      // In Hilbert order each walk starts near the previous one's end.
      for (const std::uint32_t k : hilbert_order_3d(q))
        out[k] = query(k, [&] { return dt_.nearest_vertex(q[3 * k], q[3 * k + 1], q[3 * k + 2]); });
    });
    return adopt(std::move(out), {ssize(q.size() / 3)});
  }
  // (m, k): nearest first, -1 where there are fewer than k vertices.
  py::array nearest_vertices(const Points& xi, py::ssize_t k) {
    const auto q = coordinates_of(xi, "xi", Check::queries, 3);
    if (k < 0) throw py::value_error("k must be >= 0, got " + std::to_string(k));
    const auto kk = static_cast<std::size_t>(k);
    std::vector<Index> out(q.size() / 3 * kk, kNone);
    locked([&] {
      for (const std::uint32_t j : hilbert_order_3d(q)) {
        const std::vector<Index> near = query(j, [&] { return dt_.nearest_vertices(q[3 * j], q[3 * j + 1], q[3 * j + 2], kk); });
        std::copy(near.begin(), near.end(), out.begin() + static_cast<std::ptrdiff_t>(j * kk));
      }
    });
    return adopt(std::move(out), {ssize(q.size() / 3), k});
  }

  // ---- changes
  Index insert(const Points& points) {
    const auto xyz = coordinates_of(points, "points", Check::shape, 3);
    try {
      return locked([&] {
        changed();
        return dt_.insert(xyz);
      });
    } catch (const InputError&) {
      coordinates_of(points, "points", Check::points, 3);  // the new points alone; else the library's message
      throw;
    }
  }
  void remove(py::ssize_t i) {
    locked([&] {
      const Index id = checked_id(i, dt_.input_size(), "remove");
      changed();
      dt_.remove(id);
    });
  }
  void move(py::ssize_t i, double x, double y, double z) {
    locked([&] {
      const Index id = checked_id(i, dt_.input_size(), "move");
      changed();
      dt_.move(id, x, y, z);
    });
  }

  std::vector<std::string> validate() {
    return locked([&] { return tessera::validate(dt_).problems; });
  }
  int dimension() {
    return locked([&] { return dt_.dimension(); });
  }
  int plane_axis() {
    return locked([&] { return dt_.plane_axis(); });
  }
  std::size_t npoints() {
    return locked([&] { return dt_.input_size(); });
  }
  std::size_t vertex_count() {
    return locked([&] { return dt_.vertex_count(); });
  }
  std::size_t parallel_insertions() {
    return locked([&] { return dt_.parallel_insertions(); });
  }

  // ---- the Voronoi cells clipped to a box (xmin, ymin, zmin, xmax, ymax, zmax), per input
  // point (a merged duplicate repeats its representative's cell): vertices (total, 3) with
  // cell i in rows vertex_offsets[i]:vertex_offsets[i+1]; its faces face_offsets[i]:...[i+1],
  // face f a loop loops[loop_offsets[f]:loop_offsets[f+1]] of indices into the cell's own
  // vertices (counter-clockwise from outside) with the id across it in face_neighbors
  // (negative: a wall, as Voronoi3 numbers them); neighbors: the sites across faces, walls
  // left out, ascending. Offsets are int64 (10^8 cells have more than 2^31 vertices).
  // Without geometry: volumes, centroids, face neighbours and neighbours only (no
  // "vertices", "vertex_offsets", "loops", "loop_offsets").
  py::dict voronoi_cells(const Points& box, unsigned threads, bool geometry) {
    if (box.ndim() != 1 || box.shape(0) != 6)
      throw py::value_error("clip must be a box (xmin, ymin, zmin, xmax, ymax, zmax), got shape " + shape_text(box));
    const double* b = box.data();
    const ClipRegion3 region = ClipRegion3::box(b[0], b[1], b[2], b[3], b[4], b[5]);
    std::vector<double> vertices, volumes, centroids;
    std::vector<std::int64_t> vertex_offsets, face_offsets, loop_offsets, neighbor_offsets;
    std::vector<std::int32_t> loops, face_neighbors, neighbors;
    std::vector<Index> representative;
    locked([&] {
      Voronoi3Options options;
      options.threads = threads;
      options.geometry = geometry;
      const Voronoi3 cells(dt_, region, options);
      const std::size_t n = cells.size();
      volumes.assign(cells.volumes().begin(), cells.volumes().end());
      representative.assign(cells.representative().begin(), cells.representative().end());
      centroids.resize(3 * n);
      vertex_offsets.assign(1, 0);
      face_offsets.assign(1, 0);
      loop_offsets.assign(1, 0);
      neighbor_offsets.assign(1, 0);
      std::size_t total_vertices = 0, total_faces = 0, total_loop = 0;
      for (std::size_t i = 0; i < n; ++i) {
        total_faces += cells.neighbors(i).size();
        if (!geometry) continue;
        const Cell3 c = cells.cell(i);
        total_vertices += c.vertices.size();
        total_loop += c.loop.size();
      }
      vertices.reserve(total_vertices);
      face_neighbors.reserve(total_faces);
      loops.reserve(total_loop);
      std::vector<std::int32_t> across;
      for (std::size_t i = 0; i < n; ++i) {
        const auto face_neighbor = cells.neighbors(i);
        if (geometry) {
          const Cell3 c = cells.cell(i);
          vertices.insert(vertices.end(), c.vertices.begin(), c.vertices.end());
          vertex_offsets.push_back(static_cast<std::int64_t>(vertices.size() / 3));
          for (std::size_t f = 0; f < c.face_count(); ++f) {
            const auto loop = c.face(f);
            loops.insert(loops.end(), loop.begin(), loop.end());
            loop_offsets.push_back(static_cast<std::int64_t>(loops.size()));
          }
        }
        face_neighbors.insert(face_neighbors.end(), face_neighbor.begin(), face_neighbor.end());
        face_offsets.push_back(static_cast<std::int64_t>(face_neighbors.size()));
        across.clear();
        for (const std::int32_t j : face_neighbor)
          if (j >= 0) across.push_back(j);
        std::sort(across.begin(), across.end());
        // A neighbour across two faces (only where rounding split one) counts once.
        across.erase(std::unique(across.begin(), across.end()), across.end());
        neighbors.insert(neighbors.end(), across.begin(), across.end());
        neighbor_offsets.push_back(static_cast<std::int64_t>(neighbors.size()));
        const auto g = cells.centroid(i);
        std::copy(g.begin(), g.end(), &centroids[3 * i]);
      }
    });
    const auto n = ssize(volumes.size());
    py::dict out;
    if (geometry) {
      const auto faces = ssize(face_neighbors.size());
      out["vertices"] = adopt(std::move(vertices), {ssize(vertices.size() / 3), 3});
      out["vertex_offsets"] = adopt(std::move(vertex_offsets), {n + 1});
      out["loop_offsets"] = adopt(std::move(loop_offsets), {faces + 1});
      out["loops"] = adopt(std::move(loops), {ssize(loops.size())});
    }
    out["volumes"] = adopt(std::move(volumes), {n});
    out["centroids"] = adopt(std::move(centroids), {n, 3});
    const auto faces = ssize(face_neighbors.size());
    out["face_offsets"] = adopt(std::move(face_offsets), {n + 1});
    out["face_neighbors"] = adopt(std::move(face_neighbors), {faces});
    out["neighbor_offsets"] = adopt(std::move(neighbor_offsets), {n + 1});
    out["neighbors"] = adopt(std::move(neighbors), {ssize(neighbors.size())});
    out["representative"] = adopt(std::move(representative), {n});
    return out;
  }

private:
  struct Arrays {
    std::shared_ptr<const Buffer> cells, nbr;
    std::size_t width = 0;
    // With `complete`: a simplex per vertex and the nonzero magnitudes of the points (for
    // the range check of queries); with ensure_star(), the simplices of each vertex (CSR).
    std::shared_ptr<const std::vector<Index>> v2s, star_offsets, star;
    double smallest = 0.0, largest = 0.0;
  };

  template <class F>
  std::invoke_result_t<F&> locked(F&& f) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> guard(mutex_);
    return f();
  }
  template <class F>
  static std::invoke_result_t<F&> query(std::size_t k, F&& f) {
    try {
      return f();
    } catch (const InputError& e) {
      throw py::value_error("xi[" + std::to_string(k) + "]: " + e.what());
    }
  }
  Arrays arrays(bool complete) {
    return locked([&] { return ensure_arrays(complete); });
  }
  Arrays ensure_arrays(bool complete) {
    if (!arrays_.cells) {
      Simplices3 s = finite_simplices(dt_);
      arrays_.width = s.width;
      arrays_.cells = std::make_shared<const Buffer>(std::move(s.cells));
      arrays_.nbr = std::make_shared<const Buffer>(std::move(s.nbr));
    }
    if (complete && !arrays_.v2s) {
      const std::size_t w = arrays_.width;
      const auto& cells = *arrays_.cells;
      std::vector<Index> v2s(dt_.input_size(), kNone);
      for (std::size_t k = 0; k < cells.size(); ++k) v2s[cells[k]] = static_cast<Index>(k / w);
      arrays_.v2s = std::make_shared<const std::vector<Index>>(std::move(v2s));
      arrays_.smallest = arrays_.largest = 0.0;
      for (const double x : dt_.points()) {
        const double mag = std::abs(x);
        if (mag == 0.0) continue;
        if (arrays_.smallest == 0.0 || mag < arrays_.smallest) arrays_.smallest = mag;
        arrays_.largest = std::max(arrays_.largest, mag);
      }
    }
    return arrays_;
  }
  // The same with the simplices of each vertex (made on first use: 4 indices per
  // tetrahedron).
  Arrays ensure_star() {
    ensure_arrays(true);
    if (!arrays_.star) {
      const std::size_t n = dt_.input_size(), w = arrays_.width;
      const auto& cells = *arrays_.cells;
      std::vector<Index> offsets(n + 1, 0);
      for (const Index v : cells) ++offsets[v + 1];
      for (std::size_t v = 0; v < n; ++v) offsets[v + 1] += offsets[v];
      std::vector<Index> star(cells.size()), fill(offsets.begin(), offsets.end() - 1);
      for (std::size_t k = 0; k < cells.size(); ++k) star[fill[cells[k]]++] = static_cast<Index>(k / w);
      arrays_.star_offsets = std::make_shared<const std::vector<Index>>(std::move(offsets));
      arrays_.star = std::make_shared<const std::vector<Index>>(std::move(star));
    }
    return arrays_;
  }
  // ValueError unless query k is within the kernel's range together with the points.
  static void check_query(const Arrays& a, const double* p, std::size_t k) {
    const double probe[5] = {p[0], p[1], p[2], a.smallest, a.largest};
    if (auto issue = find_range_issue(std::span<const double>(probe, 5), 3))
      throw py::value_error("xi[" + std::to_string(k) + "]: " + issue->message +
                            " (together with the triangulation's points)");
  }
  // Delaunay3::locate, its answer mapped to a simplex having the vertex, edge, facet or
  // cell found (searched among the simplices of its first vertex).
  Index locate_with_library(const double* p, std::size_t k) {
    const Arrays a = ensure_star();
    const Location3 at = query(k, [&] { return dt_.locate(p[0], p[1], p[2]); });
    std::size_t count = 0;
    switch (at.kind) {
      case Location3Kind::on_vertex: count = 1; break;
      case Location3Kind::on_edge: count = 2; break;
      case Location3Kind::on_facet: count = 3; break;
      case Location3Kind::in_cell: count = 4; break;
      default: break;
    }
    return count > 0 && a.width > 0 ? simplex_with(a, at.vertices, count) : kNone;
  }
  void changed() {
    arrays_ = {};
    points_.reset();
  }
  // Dimension 2: f(u, w) for each planar hull edge, counter-clockwise (as convex_hull()).
  template <class F>
  static void planar_hull_edges(const Arrays& a, F&& f) {
    const auto& cells = *a.cells;
    const auto& nbr = *a.nbr;
    for (std::size_t t = 0; t < cells.size() / 3; ++t)
      for (std::size_t j = 0; j < 3; ++j)
        if (nbr[3 * t + j] == kNone) f(cells[3 * t + (j + 1) % 3], cells[3 * t + (j + 2) % 3]);
  }
  // A simplex having the `count` given vertices, among those of the first.
  static Index simplex_with(const Arrays& a, const Index* vertices, std::size_t count) {
    const std::size_t w = a.width;
    const auto& cells = *a.cells;
    const Index v = vertices[0];
    if (v >= a.v2s->size()) return kNone;
    for (Index k = (*a.star_offsets)[v]; k < (*a.star_offsets)[v + 1]; ++k) {
      const Index t = (*a.star)[k];
      const Index* c = &cells[w * std::size_t{t}];
      std::size_t found = 1;
      for (std::size_t i = 1; i < count; ++i)
        found += std::find(c, c + w, vertices[i]) != c + w;
      if (found == count) return t;
    }
    return kNone;
  }

  std::mutex mutex_;
  Delaunay3 dt_;
  Arrays arrays_;
  std::shared_ptr<const std::vector<double>> points_;
};

}  // namespace
}  // namespace tessera::python

namespace tessera::python {

// A proximity graph of (n, 2) or (n, 3) points as an (m, 2) array of point indices.
py::array proximity_graph(const Points& points, const std::string& kind, std::size_t k) {
  const int d = points.ndim() == 2 ? static_cast<int>(points.shape(1)) : 0;
  if (d != 2 && d != 3) throw py::value_error("points must have shape (n, 2) or (n, 3), got " + shape_text(points));
  const auto xyz = coordinates_of(points, "points", Check::points, d);
  if (kind != "emst" && kind != "rng" && kind != "gabriel" && kind != "nng" && kind != "knn" && kind != "delaunay")
    throw py::value_error("unknown kind '" + kind + "' (emst, rng, gabriel, nng, knn, delaunay)");
  std::vector<Edge> edges;
  {
    py::gil_scoped_release release;
    auto graph = [&](const auto& dt) {
      if (kind == "emst") return euclidean_mst(dt);
      if (kind == "rng") return relative_neighborhood_graph(dt);
      if (kind == "gabriel") return gabriel_graph(dt);
      if (kind == "nng") return nearest_neighbor_graph(dt);
      if (kind == "knn") return k_nearest_neighbor_graph(dt, k);
      return delaunay_edges(dt);
    };
    edges = d == 2 ? graph(Delaunay2(xyz)) : graph(Delaunay3(xyz));
  }
  std::vector<Index> flat;
  flat.reserve(2 * edges.size());
  for (const Edge& e : edges) {
    flat.push_back(e.a);
    flat.push_back(e.b);
  }
  return adopt(std::move(flat), {ssize(edges.size()), 2});
}

// The largest empty circle (or sphere) centred in the hull of (n, 2) (or (n, 3)) points:
// (centre, radius, sites).
py::tuple largest_empty_circle(const Points& points) {
  const int d = points.ndim() == 2 ? static_cast<int>(points.shape(1)) : 0;
  if (d != 2 && d != 3) throw py::value_error("points must have shape (n, 2) or (n, 3), got " + shape_text(points));
  const auto xyz = coordinates_of(points, "points", Check::points, d);
  py::list centre, sites;
  double radius = 0.0;
  auto result = [&](const double* c, double r, const Index* ids, int count) {
    for (int k = 0; k < d; ++k) centre.append(c[k]);
    radius = r;
    for (int k = 0; k < count; ++k)
      if (ids[k] != kNone) sites.append(ids[k]);
  };
  if (d == 2) {
    EmptyCircle c;
    {
      py::gil_scoped_release release;
      c = tessera::largest_empty_circle(Delaunay2(xyz));
    }
    result(c.centre, c.radius, c.sites, 3);
  } else {
    EmptySphere s;
    {
      py::gil_scoped_release release;
      s = tessera::largest_empty_sphere(Delaunay3(xyz));
    }
    result(s.centre, s.radius, s.sites, 4);
  }
  return py::make_tuple(py::tuple(centre), radius, sites);
}

}  // namespace tessera::python

PYBIND11_MODULE(_tessera, m) {
  using tessera::python::Triangulation2;
  using tessera::python::Triangulation3;
  m.doc() = "Exact Delaunay triangulations and Voronoi diagrams (the C++ core of the tessera package)";
  // The library's input errors are the caller's: ValueError, with the library's message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tessera::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const tessera::Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  m.def("proximity_graph", &tessera::python::proximity_graph, py::arg("points"), py::arg("kind"), py::arg("k"));
  m.def("largest_empty_circle", &tessera::python::largest_empty_circle, py::arg("points"));
  m.attr("max_points") = tessera::Delaunay2::kMaxPoints;
  m.attr("max_points3") = tessera::Delaunay3::kMaxPoints;
  py::class_<Triangulation2>(m, "Triangulation2")
      .def(py::init<const tessera::python::Points&, std::uint64_t, const std::string&, unsigned>(), py::arg("points"),
           py::arg("seed") = 0, py::arg("algorithm") = "incremental", py::arg("threads") = 0)
      .def("points", &Triangulation2::points)
      .def("simplices", &Triangulation2::simplices)
      .def("neighbors", &Triangulation2::neighbors)
      .def("vertex_to_simplex", &Triangulation2::vertex_to_simplex)
      .def("vertex_of_input", &Triangulation2::vertex_of_input)
      .def("hull", &Triangulation2::hull, py::arg("extreme_only") = false)
      .def("convex_hull", &Triangulation2::convex_hull)
      .def("coplanar", &Triangulation2::coplanar)
      .def("vertex_neighbor_vertices", &Triangulation2::vertex_neighbor_vertices)
      .def("find_simplex", &Triangulation2::find_simplex, py::arg("xi"))
      .def("nearest_vertex", &Triangulation2::nearest_vertex, py::arg("xi"))
      .def("nearest_vertices", &Triangulation2::nearest_vertices, py::arg("xi"), py::arg("k"))
      .def("insert", &Triangulation2::insert, py::arg("points"))
      .def("remove", &Triangulation2::remove, py::arg("i"))
      .def("move", &Triangulation2::move, py::arg("i"), py::arg("x"), py::arg("y"))
      .def("validate", &Triangulation2::validate)
      .def("dimension", &Triangulation2::dimension)
      .def("npoints", &Triangulation2::npoints)
      .def("vertex_count", &Triangulation2::vertex_count)
      .def("voronoi", &Triangulation2::voronoi)
      .def("regions", &Triangulation2::regions)
      .def("clip", &Triangulation2::clip, py::arg("region"));
  py::class_<Triangulation3>(m, "Triangulation3")
      .def(py::init<const tessera::python::Points&, std::uint64_t, unsigned>(), py::arg("points"), py::arg("seed") = 0,
           py::arg("threads") = 0)
      .def("points", &Triangulation3::points)
      .def("simplices", &Triangulation3::simplices)
      .def("neighbors", &Triangulation3::neighbors)
      .def("vertex_to_simplex", &Triangulation3::vertex_to_simplex)
      .def("vertex_of_input", &Triangulation3::vertex_of_input)
      .def("hull", &Triangulation3::hull, py::arg("extreme_only") = false)
      .def("convex_hull", &Triangulation3::convex_hull)
      .def("coplanar", &Triangulation3::coplanar)
      .def("vertex_neighbor_vertices", &Triangulation3::vertex_neighbor_vertices)
      .def("find_simplex", &Triangulation3::find_simplex, py::arg("xi"))
      .def("nearest_vertex", &Triangulation3::nearest_vertex, py::arg("xi"))
      .def("nearest_vertices", &Triangulation3::nearest_vertices, py::arg("xi"), py::arg("k"))
      .def("insert", &Triangulation3::insert, py::arg("points"))
      .def("remove", &Triangulation3::remove, py::arg("i"))
      .def("move", &Triangulation3::move, py::arg("i"), py::arg("x"), py::arg("y"), py::arg("z"))
      .def("validate", &Triangulation3::validate)
      .def("dimension", &Triangulation3::dimension)
      .def("plane_axis", &Triangulation3::plane_axis)
      .def("npoints", &Triangulation3::npoints)
      .def("vertex_count", &Triangulation3::vertex_count)
      .def("parallel_insertions", &Triangulation3::parallel_insertions)
      .def("voronoi_cells", &Triangulation3::voronoi_cells, py::arg("clip"), py::arg("threads") = 0,
           py::arg("geometry") = true);
}
