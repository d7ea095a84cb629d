// The hidden points of a weighted triangulation by grid bucket, for the one question a
// removal asks: which hidden points lie in a box (those the removal may bring back)? Kept
// as intrusive lists over input ids, in plain vectors, so that the triangulation stays
// copyable. Part of the engine's state (triangulation2.hpp, triangulation3.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tessera/core.hpp"

namespace tessera::detail {

template <int D>
struct HiddenGrid {
  // Per input: its place in the triangulation's hidden list (kNone: not hidden), and its
  // neighbours in its bucket's list.
  std::vector<std::uint32_t> at, next, prev;
  std::vector<std::uint32_t> head;  // per bucket: the first input, kNone
  double lo[D] = {}, scale[D] = {};
  std::uint32_t cells[D] = {};

  bool made() const noexcept { return !head.empty(); }
  std::size_t buckets() const noexcept { return head.size(); }
  bool hidden(std::uint32_t id) const noexcept { return id < at.size() && at[id] != kNone; }

  // About one bucket per hidden point over the box [box_lo, box_hi] (points outside it go to
  // the border buckets); `hidden` is the list, `inputs` the number of inputs.
  void make(const double* points, std::size_t inputs, const std::vector<std::uint32_t>& hidden, const double* box_lo,
            const double* box_hi) {
    const double per_axis = std::max(1.0, std::floor(std::pow(static_cast<double>(hidden.size()) + 1.0, 1.0 / D)));
    std::size_t total = 1;
    for (int k = 0; k < D; ++k) {
      const double extent = box_hi[k] - box_lo[k];
      cells[k] = extent > 0.0 && std::isfinite(extent) ? static_cast<std::uint32_t>(per_axis) : 1u;
      lo[k] = box_lo[k];
      scale[k] = extent > 0.0 && std::isfinite(extent) ? cells[k] / extent : 0.0;
      total *= cells[k];
    }
    head.assign(total, kNone);
    at.assign(inputs, kNone);
    next.assign(inputs, kNone);
    prev.assign(inputs, kNone);
    for (std::uint32_t k = 0; k < hidden.size(); ++k) add(hidden[k], points + D * std::size_t{hidden[k]}, k);
  }
  void forget() { *this = HiddenGrid(); }

  // The bucket coordinate of x on axis k: monotone in x (so that a box's corners bound the
  // buckets of the points in it), clamped to the grid.
  std::uint32_t coordinate(int k, double x) const noexcept {
    const double t = (x - lo[k]) * scale[k];
    if (!(t > 0.0)) return 0;
    return t >= cells[k] ? cells[k] - 1 : static_cast<std::uint32_t>(t);
  }
  std::size_t bucket(const double* p) const noexcept {
    std::size_t b = 0;
    for (int k = D - 1; k >= 0; --k) b = b * cells[k] + coordinate(k, p[k]);
    return b;
  }

  // Input `id` at p is hidden, at place `place` of the list.
  void add(std::uint32_t id, const double* p, std::uint32_t place) {
    if (id >= at.size()) {
      at.resize(id + 1, kNone);
      next.resize(id + 1, kNone);
      prev.resize(id + 1, kNone);
    }
    at[id] = place;
    const std::size_t b = bucket(p);
    next[id] = head[b];
    prev[id] = kNone;
    if (head[b] != kNone) prev[head[b]] = id;
    head[b] = id;
  }
  // Input `id` at p is no longer hidden (its place in the list is the caller's to fill).
  void erase(std::uint32_t id, const double* p) {
    if (prev[id] != kNone) next[prev[id]] = next[id];
    else head[bucket(p)] = next[id];
    if (next[id] != kNone) prev[next[id]] = prev[id];
    at[id] = kNone;
  }

  // Calls f(id) for every hidden input whose bucket meets the box [q_lo, q_hi].
  template <class F>
  void for_each_near(const double* q_lo, const double* q_hi, F&& f) const {
    std::uint32_t from[D], to[D], i[D];
    for (int k = 0; k < D; ++k) {
      from[k] = coordinate(k, q_lo[k]);
      to[k] = coordinate(k, q_hi[k]);
      i[k] = from[k];
    }
    while (true) {
      std::size_t b = 0;
      for (int k = D - 1; k >= 0; --k) b = b * cells[k] + i[k];
      for (std::uint32_t id = head[b]; id != kNone; id = next[id]) f(id);
      int k = 0;
      while (k < D && i[k] == to[k]) i[k] = from[k], ++k;
      if (k == D) return;
      ++i[k];
    }
  }
};

}  // namespace tessera::detail
