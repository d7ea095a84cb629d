// A small convex polyhedron cut by planes: the working shape of a 3D Voronoi cell.
//
// Stored as faces (loops of vertex indices, counter-clockwise seen from outside, each with
// the id of what lies across it) over a vertex array. A cut by the half-space n . x <= c
// keeps the vertices with n . x - c <= 0 (those exactly on the plane stay, unmoved), clips
// every face like Sutherland-Hodgman, and closes the hole with one new face made of the
// clipped faces' new edges: in a face the new edge runs from where the loop leaves the
// half-space to where it comes back, so the cap, which borders that edge from the other
// side, runs from the second to the first. Each crossing point is computed once per edge
// (both faces of the edge share it), so the faces stay glued.
//
// Sizes: a uniform cell has about 15 faces and 26 vertices. The buffers are reused from
// cell to cell: no allocation once they have grown.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tessera::detail {

class CellPolyhedron {
public:
  static constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;

  void clear() noexcept {
    xyz_.clear();
    face_end_.clear();
    loop_.clear();
    label_.clear();
    extent_ = 0.0;
  }
  bool empty() const noexcept { return face_end_.empty(); }
  std::size_t vertex_count() const noexcept { return xyz_.size() / 3; }
  std::size_t face_count() const noexcept { return face_end_.size(); }
  const double* vertex(std::size_t k) const noexcept { return &xyz_[3 * k]; }
  std::uint32_t face_begin(std::size_t f) const noexcept { return f == 0 ? 0 : face_end_[f - 1]; }
  std::uint32_t face_end(std::size_t f) const noexcept { return face_end_[f]; }
  std::uint32_t loop(std::size_t k) const noexcept { return loop_[k]; }
  std::int32_t label(std::size_t f) const noexcept { return label_[f]; }
  // The largest coordinate magnitude of a vertex (the scale of the rounding errors).
  double extent() const noexcept { return extent_; }

  // The box [lo, hi] with the wall labels -1 .. -6 (voro++'s numbering).
  void set_box(const double* lo, const double* hi) {
    clear();
    for (int k = 0; k < 8; ++k) {
      xyz_.push_back((k & 1) ? hi[0] : lo[0]);
      xyz_.push_back((k & 2) ? hi[1] : lo[1]);
      xyz_.push_back((k & 4) ? hi[2] : lo[2]);
    }
    // Corner k has bit 0 for x, 1 for y, 2 for z; each loop counter-clockwise from outside.
    static constexpr std::uint32_t kFaces[6][4] = {
        {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (int f = 0; f < 6; ++f) {
      loop_.insert(loop_.end(), kFaces[f], kFaces[f] + 4);
      face_end_.push_back(static_cast<std::uint32_t>(loop_.size()));
      label_.push_back(-1 - f);
    }
    update_extent();
  }

  // This polyhedron = `shape` moved by -origin and scaled by `unit`.
  void load(const CellPolyhedron& shape, const double* origin, double unit) {
    xyz_.resize(shape.xyz_.size());
    for (std::size_t k = 0; k < xyz_.size(); k += 3) {
      xyz_[k] = (shape.xyz_[k] - origin[0]) * unit;
      xyz_[k + 1] = (shape.xyz_[k + 1] - origin[1]) * unit;
      xyz_[k + 2] = (shape.xyz_[k + 2] - origin[2]) * unit;
    }
    face_end_ = shape.face_end_;
    loop_ = shape.loop_;
    label_ = shape.label_;
    update_extent();
  }
  // The inverse map, vertices only: x -> origin + x / unit.
  void unload(const double* origin, double unit) {
    const double inverse = 1.0 / unit;
    for (std::size_t k = 0; k < xyz_.size(); k += 3)
      for (int a = 0; a < 3; ++a) xyz_[k + a] = origin[a] + xyz_[k + a] * inverse;
    update_extent();
  }
  void set_coordinate(std::size_t k, int axis, double value) noexcept { xyz_[3 * k + axis] = value; }

  // Side values n . x - c of every vertex, for cut(). Values within `snap` count as on the
  // plane: where many planes meet in one point (the cell of the center of points on a
  // sphere), their rounded vertices would otherwise be classified inconsistently, and the
  // hole of a cut would not close. Returns how the plane meets the polyhedron: 0 no vertex
  // strictly outside (nothing to cut), 1 a clear cut, 2 a cut with some vertex within
  // `tolerance` of the plane (the caller may want an exact opinion).
  int classify(const double* n, double c, double tolerance, double snap) {
    const std::size_t m = vertex_count();
    side_.resize(m);
    bool outside = false, marginal = false;
    for (std::size_t k = 0; k < m; ++k) {
      const double* p = &xyz_[3 * k];
      double s = n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - c;
      marginal |= std::abs(s) <= tolerance;
      if (std::abs(s) <= snap) s = 0.0;
      side_[k] = s;
      outside |= s > 0.0;
    }
    if (!outside) return 0;
    return marginal ? 2 : 1;
  }

  // Cuts by the plane of the last classify(); the new face gets `label`. May leave the
  // polyhedron empty.
  void cut(std::int32_t label) {
    const std::size_t m = vertex_count();
    remap_.resize(m);
    next_xyz_.clear();
    std::uint32_t count = 0;
    for (std::size_t k = 0; k < m; ++k) {
      if (side_[k] <= 0.0) {
        remap_[k] = count++;
        next_xyz_.insert(next_xyz_.end(), &xyz_[3 * k], &xyz_[3 * k] + 3);
      } else {
        remap_[k] = kNoVertex;
      }
    }
    if (count == 0) {
      clear();
      return;
    }
    crossings_.clear();
    cap_edges_.clear();
    next_loop_.clear();
    next_face_end_.clear();
    next_label_.clear();
    const std::size_t faces = face_count();
    for (std::size_t f = 0; f < faces; ++f) {
      const std::uint32_t b = face_begin(f), e = face_end_[f];
      // Start at a kept vertex, so that every return into the half-space follows a leave.
      std::uint32_t start = e;
      bool cut_here = false;
      for (std::uint32_t j = b; j < e; ++j) {
        const bool in = side_[loop_[j]] <= 0.0;
        if (in && start == e) start = j;
        cut_here |= !in;
      }
      if (start == e) continue;  // wholly outside
      const std::size_t first = next_loop_.size();
      if (!cut_here) {  // wholly kept (the common case): renumbered only
        for (std::uint32_t j = b; j < e; ++j) next_loop_.push_back(remap_[loop_[j]]);
        next_face_end_.push_back(static_cast<std::uint32_t>(next_loop_.size()));
        next_label_.push_back(label_[f]);
        continue;
      }
      std::uint32_t left_at = kNoVertex;
      std::uint32_t jp = start;
      for (std::uint32_t step = b; step < e; ++step) {
        const std::uint32_t jq = jp + 1 == e ? b : jp + 1;
        const std::uint32_t p = loop_[jp], q = loop_[jq];
        jp = jq;
        const bool p_in = side_[p] <= 0.0, q_in = side_[q] <= 0.0;
        if (p_in) emit(remap_[p], first);
        if (p_in && !q_in) {
          left_at = crossing(p, q, count);
          emit(left_at, first);
        } else if (!p_in && q_in) {
          const std::uint32_t back_at = crossing(q, p, count);
          emit(back_at, first);
          if (left_at != kNoVertex && left_at != back_at) cap_edges_.push_back({back_at, left_at});
        }
      }
      while (next_loop_.size() > first + 1 && next_loop_.back() == next_loop_[first]) next_loop_.pop_back();
      if (next_loop_.size() - first < 3) {
        next_loop_.resize(first);
        continue;
      }
      next_face_end_.push_back(static_cast<std::uint32_t>(next_loop_.size()));
      next_label_.push_back(label_[f]);
    }
    // The cap: follow the new edges around the hole.
    cap_next_.assign(count, kNoVertex);
    for (const auto& edge : cap_edges_) cap_next_[edge.from] = edge.to;
    for (const auto& edge : cap_edges_) {
      if (cap_next_[edge.from] == kNoVertex) continue;  // already on a loop
      const std::size_t first = next_loop_.size();
      std::uint32_t x = edge.from;
      do {
        next_loop_.push_back(x);
        const std::uint32_t y = cap_next_[x];
        cap_next_[x] = kNoVertex;
        x = y;
      } while (x != edge.from && x != kNoVertex);
      // A chain that does not close (only where rounding made the classification
      // inconsistent) is dropped, as are loops of fewer than three vertices.
      if (x == kNoVertex || next_loop_.size() - first < 3) {
        next_loop_.resize(first);
        continue;
      }
      next_face_end_.push_back(static_cast<std::uint32_t>(next_loop_.size()));
      next_label_.push_back(label);
    }
    xyz_.swap(next_xyz_);
    loop_.swap(next_loop_);
    face_end_.swap(next_face_end_);
    label_.swap(next_label_);
    if (face_end_.size() < 4) clear();
    else update_extent();
  }

private:
  struct Crossing {
    std::uint32_t in, out, index;
  };
  struct CapEdge {
    std::uint32_t from, to;
  };

  void emit(std::uint32_t v, std::size_t first) {
    if (next_loop_.size() > first && next_loop_.back() == v) return;
    next_loop_.push_back(v);
  }

  // The point where edge (in, out) crosses the plane: `in` itself when it lies on it.
  std::uint32_t crossing(std::uint32_t in, std::uint32_t out, std::uint32_t& count) {
    const double si = side_[in];
    if (si == 0.0) return remap_[in];
    for (const auto& c : crossings_)
      if (c.in == in && c.out == out) return c.index;
    const double so = side_[out];
    const double t = si / (si - so);  // in [0, 1): si < 0 < so
    const double* a = &xyz_[3 * in];
    const double* b = &xyz_[3 * out];
    for (int axis = 0; axis < 3; ++axis) next_xyz_.push_back(a[axis] + t * (b[axis] - a[axis]));
    crossings_.push_back({in, out, count});
    return count++;
  }

  void update_extent() noexcept {
    double e = 0.0;
    for (const double x : xyz_) e = std::max(e, std::abs(x));
    extent_ = e;
  }

  std::vector<double> xyz_;
  std::vector<std::uint32_t> face_end_, loop_;
  std::vector<std::int32_t> label_;
  double extent_ = 0.0;
  // Scratch of cut().
  std::vector<double> side_, next_xyz_;
  std::vector<std::uint32_t> remap_, cap_next_, next_face_end_, next_loop_;
  std::vector<std::int32_t> next_label_;
  std::vector<Crossing> crossings_;
  std::vector<CapEdge> cap_edges_;
};

}  // namespace tessera::detail
