// tessera._tessera: the C++ side of the Python module, binding code only. Two classes,
// Triangulation2 and Triangulation3, hold a Delaunay2 / Delaunay3 and hand out numpy arrays
// over the library's own vectors (a capsule keeps the vector alive, no copy): the flat
// arrays and batch queries of tessera/arrays.hpp. python/tessera/__init__.py builds the
// scipy-shaped classes on them.
//
// Every call that touches the triangulation releases the GIL and takes the object's mutex,
// so Python threads may share an object and build or query different ones in parallel.
// Index arrays are the library's uint32 vectors seen as int32: kNone (0xFFFFFFFF) reads as
// -1, scipy's "none", and ids stay below Delaunay2::kMaxPoints, Delaunay3::kMaxPoints < 2^31.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "tessera/alpha.hpp"
#include "tessera/arrays.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/error.hpp"
#include "tessera/proximity.hpp"
#include "tessera/reconstruct.hpp"
#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"
#include "tessera/voronoi2.hpp"
#include "tessera/voronoi3.hpp"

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

// uint32 is seen as int32 (see above).
template <class T>
py::dtype dtype_of() {
  return py::dtype::of<std::conditional_t<std::is_same_v<T, std::uint32_t>, std::int32_t, T>>();
}

// A numpy array that takes over a vector.
template <class T>
py::array adopt(std::vector<T>&& v, std::vector<py::ssize_t> shape, bool writeable = true) {
  auto owner = std::make_shared<std::vector<T>>(std::move(v));
  const void* data = owner->data();
  return view(std::move(owner), data, dtype_of<T>(), std::move(shape), {}, writeable);
}
// A read-only numpy array over a vector that `owner` holds.
template <class Owner, class T, class A>
py::array share(const std::shared_ptr<Owner>& owner, const std::vector<T, A>& v, std::vector<py::ssize_t> shape) {
  return view(owner, v.data(), dtype_of<T>(), std::move(shape));
}

py::ssize_t ssize(std::size_t n) { return static_cast<py::ssize_t>(n); }

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// The coordinates of an (n, d) array (ValueError for another shape); the library checks the
// values.
std::span<const double> coordinates_of(const Points& a, const char* name, int d) {
  if (a.ndim() != 2 || a.shape(1) != d)
    throw py::value_error(std::string(name) + " must have shape (n, " + std::to_string(d) + "), got " +
                          shape_text(a));
  return {a.data(), static_cast<std::size_t>(a.size())};
}

// Runs f; the library's RangeError becomes a ValueError naming the entry as numpy indexes
// the array `name` (its values counted as the library counts them).
template <class F>
std::invoke_result_t<F&> naming(const char* name, F&& f) {
  try {
    return f();
  } catch (const RangeError& e) {
    const auto d = static_cast<std::size_t>(e.dimension());
    std::string where = std::string(name) + "[" + std::to_string(e.point());
    if (!e.in_weights()) where += ", " + std::to_string(e.index() % d);
    throw py::value_error(where + "]: " + e.issue() +
                          (std::string(name) == "xi" && e.kind() == RangeIssue::Kind::spread
                               ? " (with the triangulation's points)"
                               : ""));
  }
}

Index checked_id(py::ssize_t i, const char* what) {
  if (i < 0) throw py::value_error("no point " + std::to_string(i) + " to " + what);
  return static_cast<Index>(std::min<py::ssize_t>(i, kNone - 1));
}

template <class DT>
constexpr bool kWeighted = std::is_same_v<DT, Regular2> || std::is_same_v<DT, Regular3>;

AlphaMode mode_of(const std::string& mode) {
  if (mode == "general") return AlphaMode::general;
  if (mode == "regularized") return AlphaMode::regularized;
  throw py::value_error("mode must be 'general' or 'regularized', got '" + mode + "'");
}

// The alpha complex of a triangulation: immutable once built, so its const queries run
// without the GIL and without a lock.
class Alpha {
public:
  explicit Alpha(AlphaComplex&& ac) : ac_(std::make_shared<const AlphaComplex>(std::move(ac))) {}
  int dimension() const { return ac_->dimension(); }
  std::size_t count(int k) const { return ac_->count(k); }
  py::array simplices(int k) const {
    const auto s = ac_->simplices(k);
    return view(ac_, s.data(), dtype_of<Index>(), {ssize(ac_->count(k)), k + 1});
  }
  py::array values(int k) const {
    const auto v = ac_->values(k);
    return view(ac_, v.data(), dtype_of<double>(), {ssize(v.size())});
  }
  py::array filtration() const {
    const auto f = ac_->filtration();
    return view(ac_, f.data(), dtype_of<Index>(), {ssize(f.size())});
  }
  std::vector<std::size_t> offsets() const {
    std::vector<std::size_t> o;
    for (int k = 0; k <= std::max(0, ac_->dimension() + 1) && k < 5; ++k) o.push_back(ac_->offset(k));
    return o;
  }
  py::array attached(int k) const {
    std::vector<std::uint8_t> a(ac_->dimension() > k ? ac_->count(k) : 0);
    for (std::uint32_t i = 0; i < a.size(); ++i) a[i] = ac_->attached(k, i);
    return adopt(std::move(a), {ssize(a.size())});
  }
  // Per dimension, the class of every simplex: 0 exterior, 1 singular, 2 regular, 3 interior.
  py::list classes(double alpha2, const std::string& mode) const {
    const AlphaMode m = mode_of(mode);
    std::vector<std::vector<std::uint8_t>> out(static_cast<std::size_t>(ac_->dimension() + 1));
    {
      py::gil_scoped_release release;
      for (int k = 0; k <= ac_->dimension(); ++k) {
        out[k].resize(ac_->count(k));
        for (std::uint32_t i = 0; i < out[k].size(); ++i) out[k][i] = static_cast<std::uint8_t>(ac_->classify(k, i, alpha2, m));
      }
    }
    py::list l;
    for (auto& c : out) {
      const auto n = ssize(c.size());
      l.append(adopt(std::move(c), {n}));
    }
    return l;
  }
  std::vector<double> spectrum(const std::string& mode) const { return ac_->spectrum(mode_of(mode)); }
  std::size_t solid_components(double alpha2) const { return ac_->solid_components(alpha2); }
  double alpha_solid() const { return ac_->alpha_solid(); }
  double optimal_alpha(std::size_t k, const std::string& mode, bool bisection) const {
    if (k < 1) throw py::value_error("components must be at least 1");
    return bisection ? ac_->optimal_alpha_by_bisection(k, mode_of(mode)) : ac_->optimal_alpha(k, mode_of(mode));
  }
  py::dict boundary(double alpha2, const std::string& mode, bool manifold) const {
    const AlphaMode m = mode_of(mode);
    AlphaBoundary b;
    {
      py::gil_scoped_release release;
      b = manifold ? ac_->manifold_boundary(alpha2) : ac_->boundary(alpha2, m);
    }
    const auto width = ssize(std::max(1, ac_->dimension()));
    py::dict d;
    const auto nf = ssize(b.facets.size()) / width;
    d["facets"] = adopt(std::move(b.facets), {nf, width});
    d["regular_facets"] = b.regular_facets;
    const auto ne = ssize(b.singular_edges.size() / 2);
    d["singular_edges"] = adopt(std::move(b.singular_edges), {ne, 2});
    const auto nv = ssize(b.singular_vertices.size());
    d["singular_vertices"] = adopt(std::move(b.singular_vertices), {nv});
    d["non_manifold"] = b.non_manifold;
    d["vertices_on_boundary"] = b.vertices_on_boundary;
    d["vertices_inside"] = b.vertices_inside;
    if (manifold) {
      d["split_edges"] = b.split_edges;
      d["split_vertices"] = b.split_vertices;
      const auto nc = ssize(b.copies.size());
      d["copies"] = adopt(std::move(b.copies), {nc});
    }
    return d;
  }
  py::dict union_of_balls(double alpha2) const {
    UnionOfBalls u;
    {
      py::gil_scoped_release release;
      u = ac_->union_of_balls(alpha2);
    }
    py::dict d;
    d["volume"] = u.volume;
    d["area"] = u.area;
    const auto n = ssize(u.ball_volume.size());
    d["ball_volume"] = adopt(std::move(u.ball_volume), {n});
    d["ball_area"] = adopt(std::move(u.ball_area), {n});
    return d;
  }
  // (dimension, birth, death) as three arrays, and the simplices (global ids).
  py::tuple persistence(double min_persistence, bool keep_zero_length) const {
    std::vector<PersistencePair> pairs;
    {
      py::gil_scoped_release release;
      pairs = ac_->persistence(min_persistence, keep_zero_length);
    }
    std::vector<std::int32_t> dim;
    std::vector<double> birth, death;
    std::vector<Index> simplices;
    for (const PersistencePair& p : pairs) {
      dim.push_back(p.dimension);
      birth.push_back(p.birth);
      death.push_back(p.death);
      simplices.push_back(p.birth_simplex);
      simplices.push_back(p.death_simplex);
    }
    const auto n = ssize(pairs.size());
    return py::make_tuple(adopt(std::move(dim), {n}), adopt(std::move(birth), {n}), adopt(std::move(death), {n}),
                          adopt(std::move(simplices), {n, 2}));
  }
  std::array<std::size_t, 3> betti(double alpha2) const { return ac_->betti(alpha2); }

private:
  std::shared_ptr<const AlphaComplex> ac_;
};

// What the triangulations share, Delaunay or regular (weighted): the triangulation, its
// arrays (made once per state), the queries, the changes and the clipped cells.
template <class DT, int D>
class Triangulation {
public:
  static constexpr int kDimension = D;
  // ---- the arrays of the triangulation (cached until the next change)
  py::array points() {
    auto p = locked([&] {
      if (!points_) points_ = std::make_shared<const std::vector<double>>(dt_.points().begin(), dt_.points().end());
      return points_;
    });
    return share(p, *p, {ssize(p->size() / D), D});
  }
  // (nsimplex, width): triangles, or tetrahedra in dimension 3 of a Triangulation3; (0, D + 1)
  // without simplices.
  py::array simplices() {
    const auto s = arrays();
    const std::size_t w = s->width ? s->width : D + 1;
    return share(s, s->vertices, {ssize(s->size()), ssize(w)});
  }
  py::array neighbors() {
    const auto s = arrays();
    const std::size_t w = s->width ? s->width : D + 1;
    return share(s, s->neighbors, {ssize(s->size()), ssize(w)});
  }
  py::array vertex_to_simplex() {
    auto v = locked([&] { return ensure_vertex_to_simplex(); });
    return share(v, *v, {ssize(v->size())});
  }
  py::array vertex_of_input() {
    auto v = locked([&] { return std::vector<Index>(dt_.vertex_of_input().begin(), dt_.vertex_of_input().end()); });
    return adopt(std::move(v), {ssize(v.size())});
  }
  py::array hull(bool extreme_only) {
    auto h = locked([&] { return hull_vertices(engine(), extreme_only); });
    return adopt(std::move(h), {ssize(h.size())});
  }
  py::array coplanar() {
    auto rows = locked([&] { return duplicate_rows(dt_.vertex_of_input(), *ensure_vertex_to_simplex()); });
    return adopt(std::move(rows), {ssize(rows.size() / 3), 3});
  }
  // scipy's (indptr, indices).
  py::tuple vertex_neighbor_vertices() {
    Adjacency a = locked([&] { return vertex_neighbors(engine(), *ensure_arrays()); });
    const auto n = ssize(a.offsets.size()), m = ssize(a.indices.size());
    return py::make_tuple(adopt(std::move(a.offsets), {n}), adopt(std::move(a.indices), {m}));
  }

  Alpha alpha_complex() {
    return Alpha(locked([&] { return AlphaComplex(dt_); }));
  }

  // ---- queries, vectorised over (m, D) arrays
  py::array find_simplex(const Points& xi) {
    const auto q = coordinates_of(xi, "xi", D);
    auto out = naming("xi", [&] { return locked([&] { return find_simplices(engine(), *ensure_arrays(), q); }); });
    return adopt(std::move(out), {ssize(q.size() / D)});
  }
  // Weighted: the vertex of least power distance (whose power cell holds the point).
  py::array nearest_vertex(const Points& xi) {
    const auto q = coordinates_of(xi, "xi", D);
    auto out = naming("xi", [&] {
      return locked([&] {
        if constexpr (kWeighted<DT>) {
          std::vector<Index> near(q.size() / D);
          for (std::size_t i = 0; i < near.size(); ++i) {
            if constexpr (D == 2) near[i] = dt_.nearest_power_vertex(q[2 * i], q[2 * i + 1]);
            else near[i] = dt_.nearest_power_vertex(q[3 * i], q[3 * i + 1], q[3 * i + 2]);
          }
          return near;
        } else {
          return nearest_vertices(dt_, q);
        }
      });
    });
    return adopt(std::move(out), {ssize(q.size() / D)});
  }
  // (m, k): nearest first, -1 where there are fewer than k vertices.
  py::array nearest_k(const Points& xi, py::ssize_t k) {
    const auto q = coordinates_of(xi, "xi", D);
    if (k < 0) throw py::value_error("k must be >= 0, got " + std::to_string(k));
    const auto kk = static_cast<std::size_t>(k);
    auto out = naming("xi", [&] { return locked([&] { return nearest_vertices(dt_, q, kk); }); });
    return adopt(std::move(out), {ssize(q.size() / D), k});
  }

  // ---- changes (unweighted; Weighted::insert_weighted takes the weights too)
  Index insert(const Points& points) {
    const auto xyz = coordinates_of(points, "points", D);
    return naming("points", [&] {
      return locked([&] {
        changed();
        return dt_.insert(xyz);
      });
    });
  }
  void remove(py::ssize_t i) {
    const Index id = checked_id(i, "remove");
    locked([&] {
      changed();
      dt_.remove(id);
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
  std::size_t parallel_insertions() {
    return locked([&] { return dt_.parallel_insertions(); });
  }

  // Moves input point i (checked by the library) to x, y (, z).
  void move(py::ssize_t i, double x, double y, double z) {
    const Index id = checked_id(i, "move");
    locked([&] {
      changed();
      if constexpr (D == 2) dt_.move(id, x, y);
      else dt_.move(id, x, y, z);
    });
  }
  // 2D: hull edges, (k, 2), counter-clockwise (scipy's convex_hull). 3D, dimension 3: the
  // hull triangles, (k, 3), counter-clockwise seen from outside (outward normals);
  // dimension 2: the planar hull edges, (k, 2); below: (0, 3).
  py::array convex_hull() {
    std::size_t width = D;
    auto facets = locked([&] {
      if constexpr (D == 2) return hull_facets(engine());
      else return hull_facets(engine(), *ensure_arrays(), width);
    });
    return adopt(std::move(facets), {ssize(facets.size() / width), ssize(width)});
  }
  int plane_axis() {
    return locked([&] { return dt_.plane_axis(); });
  }

  // ---- 2D: the cells (weighted: the power cells) clipped to a box (4 values) or to a
  // convex polygon ((k, 2), counter-clockwise).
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

  // ---- 3D: the cells (weighted: the power cells) clipped to a box (xmin, ymin, zmin,
  // xmax, ymax, zmax): the arrays of CellArrays3 (arrays.hpp), shared; without geometry no
  // "vertices", "vertex_offsets", "loops", "loop_offsets".
  py::dict voronoi_cells(const Points& box, unsigned threads, bool geometry) {
    if (box.ndim() != 1 || box.shape(0) != 6)
      throw py::value_error("clip must be a box (xmin, ymin, zmin, xmax, ymax, zmax), got shape " + shape_text(box));
    const double* b = box.data();
    const ClipRegion3 region = ClipRegion3::box(b[0], b[1], b[2], b[3], b[4], b[5]);
    auto cells = std::make_shared<CellArrays3>();
    locked([&] {
      Voronoi3Options options;
      options.threads = threads;
      options.geometry = geometry;
      *cells = cell_arrays(Voronoi3(dt_, region, options));
    });
    const CellArrays3& a = *cells;
    const auto n = ssize(a.volumes.size()), faces = ssize(a.face_neighbors.size());
    py::dict out;
    if (geometry) {
      out["vertices"] = share(cells, a.vertices, {ssize(a.vertices.size() / 3), 3});
      out["vertex_offsets"] = share(cells, a.vertex_offsets, {n + 1});
      out["loop_offsets"] = share(cells, a.loop_offsets, {faces + 1});
      out["loops"] = share(cells, a.loops, {ssize(a.loops.size())});
    }
    out["volumes"] = share(cells, a.volumes, {n});
    out["centroids"] = share(cells, a.centroids, {n, 3});
    out["face_offsets"] = share(cells, a.face_offsets, {n + 1});
    out["face_neighbors"] = share(cells, a.face_neighbors, {faces});
    out["neighbor_offsets"] = share(cells, a.neighbor_offsets, {n + 1});
    out["neighbors"] = share(cells, a.neighbors, {ssize(a.neighbors.size())});
    out["representative"] = share(cells, a.representative, {n});
    return out;
  }

protected:
  // Builds the triangulation of (n, D) points.
  template <class Options>
  void build(const Points& points, const Options& options) {
    const auto xyz = coordinates_of(points, "points", D);
    naming("points", [&] { locked([&] { dt_ = DT(xyz, options); }); });
  }
  // The engine, for the array functions (arrays.hpp) that read triangles and points.
  const auto& engine() const noexcept {
    if constexpr (kWeighted<DT>) return detail::engine_of(dt_);
    else return dt_;
  }
  // Runs f without the GIL, holding this object's mutex.
  template <class F>
  std::invoke_result_t<F&> locked(F&& f) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> guard(mutex_);
    return f();
  }
  // The arrays of the current state, made on first use (with the mutex held).
  std::shared_ptr<const Simplices> ensure_arrays() {
    if (!simplices_) simplices_ = std::make_shared<const Simplices>(finite_simplices(engine()));
    return simplices_;
  }
  std::shared_ptr<const Simplices> arrays() {
    return locked([&] { return ensure_arrays(); });
  }
  std::shared_ptr<const std::vector<Index>> ensure_vertex_to_simplex() {
    if (!vertex_to_simplex_)
      vertex_to_simplex_ =
          std::make_shared<const std::vector<Index>>(tessera::vertex_to_simplex(*ensure_arrays(), dt_.input_size()));
    return vertex_to_simplex_;
  }
  // Before any change (with the mutex held).
  void changed() {
    simplices_.reset();
    vertex_to_simplex_.reset();
    points_.reset();
  }
  std::mutex mutex_;
  DT dt_;
  std::shared_ptr<const Simplices> simplices_;
  std::shared_ptr<const std::vector<Index>> vertex_to_simplex_;
  std::shared_ptr<const std::vector<double>> points_;
};

class Triangulation2 : public Triangulation<Delaunay2, 2> {
public:
  Triangulation2(const Points& points, std::uint64_t seed, const std::string& algorithm, unsigned threads) {
    const auto parsed = parse_delaunay2_algorithm(algorithm);
    if (!parsed) {
      std::string names;
      for (const auto n : delaunay2_algorithm_names()) names += (names.empty() ? "" : ", ") + std::string(n);
      throw py::value_error("unknown algorithm '" + algorithm + "' (" + names + ")");
    }
    build(points, Delaunay2Options{.seed = seed, .algorithm = *parsed, .threads = threads});
  }
  // ---- the Voronoi diagram
  // vertices (f, 2): the circumcenter of simplex t is row t; ridge_points, ridge_vertices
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
    const Adjacency a = locked([&] { return voronoi_regions(dt_, *ensure_arrays()); });
    const std::size_t n = a.offsets.size() - 1;
    py::list out(n);
    for (std::size_t v = 0; v < n; ++v) {
      const auto cells = a.of(v);
      py::list region(cells.size());
      for (std::size_t k = 0; k < cells.size(); ++k)
        PyList_SET_ITEM(region.ptr(), static_cast<py::ssize_t>(k), PyLong_FromLong(static_cast<std::int32_t>(cells[k])));
      PyList_SET_ITEM(out.ptr(), static_cast<py::ssize_t>(v), region.release().ptr());
    }
    return out;
  }
};

class Triangulation3 : public Triangulation<Delaunay3, 3> {
public:
  Triangulation3(const Points& points, std::uint64_t seed, unsigned threads) {
    build(points, Delaunay3Options{.seed = seed, .threads = threads});
  }
};

// The regular triangulation of weighted points (w = r^2), and its power cells.
template <class RT, int D>
class Weighted : public Triangulation<RT, D> {
public:
  Weighted(const Points& points, const Points& weights, std::uint64_t seed, unsigned threads) {
    const auto xyz = coordinates_of(points, "points", D);
    const auto w = weights_of(weights, xyz.size() / D);
    if constexpr (D == 2) {
      naming("points", [&] { this->locked([&] { this->dt_ = RT(xyz, w, Delaunay2Options{.seed = seed, .threads = threads}); }); });
    } else {
      naming("points", [&] { this->locked([&] { this->dt_ = RT(xyz, w, Delaunay3Options{.seed = seed, .threads = threads}); }); });
    }
  }
  py::array weights() {
    auto w = this->locked([&] { return std::vector<double>(this->dt_.weights().begin(), this->dt_.weights().end()); });
    return adopt(std::move(w), {ssize(w.size())});
  }
  // The hidden input points, ascending.
  py::array hidden() {
    auto h = this->locked([&] { return this->dt_.hidden(); });
    return adopt(std::move(h), {ssize(h.size())});
  }
  Index insert_weighted(const Points& points, const Points& weights) {
    const auto xyz = coordinates_of(points, "points", D);
    const auto w = weights_of(weights, xyz.size() / D);
    return naming("points", [&] {
      return this->locked([&] {
        this->changed();
        return this->dt_.insert(xyz, w);
      });
    });
  }
  void set_weight(py::ssize_t i, double w) {
    const Index id = checked_id(i, "reweight");
    this->locked([&] {
      this->changed();
      this->dt_.set_weight(id, w);
    });
  }

private:
  static std::span<const double> weights_of(const Points& weights, std::size_t n) {
    if (weights.ndim() != 1 || static_cast<std::size_t>(weights.shape(0)) != n)
      throw py::value_error("weights must have shape (" + std::to_string(n) + ",), one per point, got shape " +
                            shape_text(weights));
    return {weights.data(), n};
  }
};

using Weighted2 = Weighted<Regular2, 2>;
using Weighted3 = Weighted<Regular3, 3>;

}  // namespace
}  // namespace tessera::python

namespace tessera::python {

// The (n, 2) or (n, 3) coordinates of `points` and their dimension.
std::pair<std::span<const double>, int> points_2d_or_3d(const Points& points) {
  const int d = points.ndim() == 2 ? static_cast<int>(points.shape(1)) : 0;
  if (d != 2 && d != 3) throw py::value_error("points must have shape (n, 2) or (n, 3), got " + shape_text(points));
  return {coordinates_of(points, "points", d), d};
}

// A proximity graph of (n, 2) or (n, 3) points as an (m, 2) array of point indices.
py::array proximity_graph(const Points& points, const std::string& kind, std::size_t k) {
  const auto [xyz, d] = points_2d_or_3d(points);
  const auto parsed = parse_graph_kind(kind);
  if (!parsed) {
    std::string names;
    for (const auto n : graph_kind_names()) names += (names.empty() ? "" : ", ") + std::string(n);
    throw py::value_error("unknown kind '" + kind + "' (" + names + ")");
  }
  const std::vector<Edge> edges = naming("points", [&, xyz = xyz, d = d] {
    py::gil_scoped_release release;
    return d == 2 ? tessera::proximity_graph(Delaunay2(xyz), *parsed, k) : tessera::proximity_graph(Delaunay3(xyz), *parsed, k);
  });
  std::vector<Index> flat;
  flat.reserve(2 * edges.size());
  for (const Edge& e : edges) {
    flat.push_back(e.a);
    flat.push_back(e.b);
  }
  return adopt(std::move(flat), {ssize(edges.size()), 2});
}

// The curves through (n, 2) points (reconstruct.hpp): (edges (m, 2), [curve], [closed]).
py::tuple reconstruct_curve(const Points& points, const std::string& method) {
  const auto [xyz, d] = points_2d_or_3d(points);
  const auto parsed = parse_curve_method(method);
  if (!parsed) throw py::value_error("unknown curve method '" + method + "' (crust, nn-crust)");
  if (d != 2) throw py::value_error("reconstruct_curve: points must be (n, 2)");
  const CurveReconstruction r = naming("points", [&, xyz = xyz] {
    py::gil_scoped_release release;
    return tessera::reconstruct_curve(Delaunay2(xyz), *parsed);
  });
  std::vector<Index> flat;
  flat.reserve(2 * r.edges.size());
  for (const Edge& e : r.edges) {
    flat.push_back(e.a);
    flat.push_back(e.b);
  }
  py::list curves, closed;
  for (const Polyline& c : r.curves) {
    curves.append(adopt(std::vector<Index>(c.vertices.begin(), c.vertices.end()), {ssize(c.vertices.size())}));
    closed.append(c.closed);
  }
  return py::make_tuple(adopt(std::move(flat), {ssize(r.edges.size()), 2}), curves, closed);
}

// The cocone surface through (n, 3) points: (indices (k,) of the input points at the
// surface's vertices, triangles (m, 3) over them).
py::tuple reconstruct_surface(const Points& points) {
  const auto [xyz, d] = points_2d_or_3d(points);
  if (d != 3) throw py::value_error("reconstruct_surface: points must be (n, 3)");
  int dimension = 0;
  const SurfaceReconstruction s = naming("points", [&, xyz = xyz] {
    py::gil_scoped_release release;
    const Delaunay3 dt(xyz);
    dimension = dt.dimension();
    return tessera::cocone(dt);
  });
  if (dimension < 3) throw py::value_error("reconstruct: the points are coplanar or fewer than four: no surface in space");
  std::vector<Index> copies(s.copies.begin(), s.copies.end()), triangles(s.triangles.begin(), s.triangles.end());
  return py::make_tuple(adopt(std::move(copies), {ssize(s.copies.size())}),
                        adopt(std::move(triangles), {ssize(s.triangles.size() / 3), 3}));
}

// The box the cells of (n, 2) or (n, 3) points are clipped to by default: (xmin, ymin,
// xmax, ymax) or (xmin, ymin, zmin, xmax, ymax, zmax).
py::array default_clip_box(const Points& points) {
  const auto [xyz, d] = points_2d_or_3d(points);
  std::vector<double> box;
  if (d == 2) {
    const auto b = tessera::default_clip_box(xyz);
    box.assign(b.begin(), b.end());
  } else {
    const ClipRegion3 r = default_clip_region(xyz);
    box = {r.lo[0], r.lo[1], r.lo[2], r.hi[0], r.hi[1], r.hi[2]};
  }
  return adopt(std::move(box), {ssize(2 * static_cast<std::size_t>(d))});
}

// The largest empty circle (or sphere) centerd in the hull of (n, 2) (or (n, 3)) points:
// (center, radius, sites).
py::tuple largest_empty_circle(const Points& points) {
  const auto [xyz, d] = points_2d_or_3d(points);
  py::list center, sites;
  double radius = 0.0;
  auto result = [&](const double* c, double r, const Index* ids, int count) {
    for (int k = 0; k < d; ++k) center.append(c[k]);
    radius = r;
    for (int k = 0; k < count; ++k)
      if (ids[k] != kNone) sites.append(ids[k]);
  };
  if (d == 2) {
    EmptyCircle c;
    {
      py::gil_scoped_release release;
      c = naming("points", [&, xyz = xyz] { return tessera::largest_empty_circle(Delaunay2(xyz)); });
    }
    result(c.center, c.radius, c.sites, 3);
  } else {
    EmptySphere s;
    {
      py::gil_scoped_release release;
      s = naming("points", [&, xyz = xyz] { return tessera::largest_empty_sphere(Delaunay3(xyz)); });
    }
    result(s.center, s.radius, s.sites, 4);
  }
  return py::make_tuple(py::tuple(center), radius, sites);
}

}  // namespace tessera::python

namespace tessera::python {

// The methods every triangulation class has; by dimension, its cells and moves.
template <class T>
void bind_common(py::class_<T>& c) {
  c.def("points", &T::points)
      .def("simplices", &T::simplices)
      .def("neighbors", &T::neighbors)
      .def("vertex_to_simplex", &T::vertex_to_simplex)
      .def("vertex_of_input", &T::vertex_of_input)
      .def("hull", &T::hull, py::arg("extreme_only") = false)
      .def("convex_hull", &T::convex_hull)
      .def("coplanar", &T::coplanar)
      .def("vertex_neighbor_vertices", &T::vertex_neighbor_vertices)
      .def("find_simplex", &T::find_simplex, py::arg("xi"))
      .def("nearest_vertex", &T::nearest_vertex, py::arg("xi"))
      .def("remove", &T::remove, py::arg("i"))
      .def("validate", &T::validate)
      .def("dimension", &T::dimension)
      .def("npoints", &T::npoints)
      .def("vertex_count", &T::vertex_count)
      .def("parallel_insertions", &T::parallel_insertions)
      .def("alpha_complex", &T::alpha_complex);
  if constexpr (T::kDimension == 2) {
    c.def("move", [](T& t, py::ssize_t i, double x, double y) { t.move(i, x, y, 0.0); }, py::arg("i"), py::arg("x"),
          py::arg("y"))
        .def("clip", &T::clip, py::arg("region"));
  } else {
    c.def("move", &T::move, py::arg("i"), py::arg("x"), py::arg("y"), py::arg("z"))
        .def("plane_axis", &T::plane_axis)
        .def("voronoi_cells", &T::voronoi_cells, py::arg("clip"), py::arg("threads") = 0, py::arg("geometry") = true);
  }
}

template <class T>
void bind_weighted(py::class_<T>& c) {
  c.def("weights", &T::weights)
      .def("hidden", &T::hidden)
      .def("insert", &T::insert_weighted, py::arg("points"), py::arg("weights"))
      .def("set_weight", &T::set_weight, py::arg("i"), py::arg("w"));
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
  m.def("reconstruct_curve", &tessera::python::reconstruct_curve, py::arg("points"), py::arg("method"));
  m.def("reconstruct_surface", &tessera::python::reconstruct_surface, py::arg("points"));
  m.def("default_clip_box", &tessera::python::default_clip_box, py::arg("points"));
  m.attr("__version__") = TESSERA_VERSION;
  m.attr("max_points") = tessera::Delaunay2::kMaxPoints;
  m.attr("max_points3") = tessera::Delaunay3::kMaxPoints;
  using tessera::python::Weighted2;
  using tessera::python::Weighted3;
  using tessera::python::Points;
  auto t2 = py::class_<Triangulation2>(m, "Triangulation2")
                .def(py::init<const Points&, std::uint64_t, const std::string&, unsigned>(), py::arg("points"),
                     py::arg("seed") = 0, py::arg("algorithm") = "incremental", py::arg("threads") = 0)
                .def("insert", &Triangulation2::insert, py::arg("points"))
                .def("nearest_vertices", &Triangulation2::nearest_k, py::arg("xi"), py::arg("k"))
                .def("voronoi", &Triangulation2::voronoi)
                .def("regions", &Triangulation2::regions);
  auto t3 = py::class_<Triangulation3>(m, "Triangulation3")
                .def(py::init<const Points&, std::uint64_t, unsigned>(), py::arg("points"), py::arg("seed") = 0,
                     py::arg("threads") = 0)
                .def("insert", &Triangulation3::insert, py::arg("points"))
                .def("nearest_vertices", &Triangulation3::nearest_k, py::arg("xi"), py::arg("k"));
  auto w2 = py::class_<Weighted2>(m, "Weighted2")
                .def(py::init<const Points&, const Points&, std::uint64_t, unsigned>(), py::arg("points"),
                     py::arg("weights"), py::arg("seed") = 0, py::arg("threads") = 0);
  auto w3 = py::class_<Weighted3>(m, "Weighted3")
                .def(py::init<const Points&, const Points&, std::uint64_t, unsigned>(), py::arg("points"),
                     py::arg("weights"), py::arg("seed") = 0, py::arg("threads") = 0);
  using tessera::python::Alpha;
  py::class_<Alpha>(m, "AlphaComplexCore")
      .def("dimension", &Alpha::dimension)
      .def("count", &Alpha::count, py::arg("k"))
      .def("simplices", &Alpha::simplices, py::arg("k"))
      .def("values", &Alpha::values, py::arg("k"))
      .def("filtration", &Alpha::filtration)
      .def("offsets", &Alpha::offsets)
      .def("attached", &Alpha::attached, py::arg("k"))
      .def("classes", &Alpha::classes, py::arg("alpha"), py::arg("mode"))
      .def("spectrum", &Alpha::spectrum, py::arg("mode"))
      .def("solid_components", &Alpha::solid_components, py::arg("alpha"))
      .def("alpha_solid", &Alpha::alpha_solid)
      .def("optimal_alpha", &Alpha::optimal_alpha, py::arg("components"), py::arg("mode"), py::arg("bisection"))
      .def("boundary", &Alpha::boundary, py::arg("alpha"), py::arg("mode"), py::arg("manifold"))
      .def("persistence", &Alpha::persistence, py::arg("min_persistence"), py::arg("keep_zero_length"))
      .def("union_of_balls", &Alpha::union_of_balls, py::arg("alpha"))
      .def("betti", &Alpha::betti, py::arg("alpha"));
  tessera::python::bind_common(t2);
  tessera::python::bind_common(t3);
  tessera::python::bind_common(w2);
  tessera::python::bind_common(w3);
  tessera::python::bind_weighted(w2);
  tessera::python::bind_weighted(w3);
}
