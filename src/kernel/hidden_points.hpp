// The hidden points of the weighted triangulations (Delaunay2 and Delaunay3 with weights_
// filled, that is Regular2 and Regular3): the list hidden_ and its grid (hidden_grid.hpp),
// kept in step over the engine's state of either dimension (D values per point).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "tessera/core.hpp"
#include "tessera/error.hpp"

namespace tessera::detail {

template <int D, class State>
const double* hidden_point(const State& dt, std::uint32_t id) {
  return dt.points_.data() + D * std::size_t{id};
}

// The grid over the box of the vertices, once needed.
template <int D, class State>
void make_hidden_grid(State& dt) {
  if (dt.hidden_grid_.made()) return;
  double lo[D], hi[D];
  std::fill(lo, lo + D, INFINITY);
  std::fill(hi, hi + D, -INFINITY);
  for (std::uint32_t i = 0; i < dt.input_size(); ++i)
    if (dt.vertex_of_input_[i] == i)
      for (int k = 0; k < D; ++k) lo[k] = std::min(lo[k], hidden_point<D>(dt, i)[k]), hi[k] = std::max(hi[k], hidden_point<D>(dt, i)[k]);
  dt.hidden_grid_.make(dt.points_.data(), dt.input_size(), dt.hidden_, lo, hi);
}

// The hidden_ entries from `from` on go into the grid, if it is made (a grid grown too
// coarse is dropped, and made again, finer, when next needed).
template <int D, class State>
void index_hidden(State& dt, std::size_t from) {
  if (!dt.hidden_grid_.made()) return;
  if (dt.hidden_.size() > 4 * dt.hidden_grid_.buckets() + 64) {
    dt.hidden_grid_.forget();
    return;
  }
  for (std::size_t k = from; k < dt.hidden_.size(); ++k)
    dt.hidden_grid_.add(dt.hidden_[k], hidden_point<D>(dt, dt.hidden_[k]), static_cast<std::uint32_t>(k));
}

// Input `id`, hidden, is no longer: out of hidden_ (the last entry takes its place) and the grid.
template <int D, class State>
void unhide(State& dt, std::uint32_t id) {
  make_hidden_grid<D>(dt);
  dt.unhid_log_.push_back(id);
  const std::uint32_t place = dt.hidden_grid_.at[id];
  dt.hidden_grid_.erase(id, hidden_point<D>(dt, id));
  if (place + 1 != dt.hidden_.size()) {
    dt.hidden_[place] = dt.hidden_.back();
    dt.hidden_grid_.at[dt.hidden_[place]] = place;
  }
  dt.hidden_.pop_back();
}

// Input `id` (its own vertex) is hidden from now on.
template <int D, class State>
void hide(State& dt, std::uint32_t id) {
  dt.hidden_.push_back(id);
  dt.hid_log_.push_back(id);
  index_hidden<D>(dt, dt.hidden_.size() - 1);
}

// After a removal: the hidden inputs in the box [lo, hi], taken out of the hidden ones, in
// id order, for the caller to insert again (the insertion hides again those that stay
// hidden).
template <int D, class State>
std::vector<std::uint32_t> take_hidden_near(State& dt, const double* lo, const double* hi) {
  std::vector<std::uint32_t> near;
  if (dt.hidden_.empty()) return near;
  make_hidden_grid<D>(dt);
  dt.hidden_grid_.for_each_near(lo, hi, [&](std::uint32_t id) { near.push_back(id); });
  std::sort(near.begin(), near.end());  // (any order gives the same cells; this one is reproducible)
  for (const std::uint32_t id : near) unhide<D>(dt, id);
  return near;
}

// InputError unless there is one weight per point (of `dim` coordinates).
inline void check_weight_count(std::size_t coordinates, std::size_t weights, int dim) {
  if (coordinates % dim == 0 && weights * dim != coordinates)
    throw InputError("weighted points need one weight per point: " + std::to_string(coordinates / dim) + " points, " +
                     std::to_string(weights) + " weights");
}

// The hidden inputs, sorted.
template <class State>
std::vector<std::uint32_t> sorted_hidden(const State& dt) {
  std::vector<std::uint32_t> out = dt.hidden_;
  std::sort(out.begin(), out.end());
  return out;
}

// Whether input `id` (live) is hidden: its vertex is.
template <class State>
bool input_hidden(const State& dt, std::uint32_t id) {
  if (id >= dt.vertex_of_input_.size() || dt.vertex_of_input_[id] == kNone) return false;
  const std::uint32_t v = dt.vertex_of_input_[id];
  if (dt.hidden_grid_.made()) return dt.hidden_grid_.hidden(v);
  return std::find(dt.hidden_.begin(), dt.hidden_.end(), v) != dt.hidden_.end();
}

// Runs `operation` and sets `hid` to what went into hidden_ and never out of it meanwhile (an
// input that left and came back was hidden before; one that came and left is not hidden
// after), sorted.
template <class State, class F>
void note_hidden(State& dt, std::vector<std::uint32_t>& hid, F&& operation) {
  dt.hid_log_.clear();
  dt.unhid_log_.clear();
  operation();
  std::sort(dt.unhid_log_.begin(), dt.unhid_log_.end());
  std::sort(dt.hid_log_.begin(), dt.hid_log_.end());
  dt.hid_log_.erase(std::unique(dt.hid_log_.begin(), dt.hid_log_.end()), dt.hid_log_.end());
  hid.clear();
  std::set_difference(dt.hid_log_.begin(), dt.hid_log_.end(), dt.unhid_log_.begin(), dt.unhid_log_.end(),
                      std::back_inserter(hid));
  dt.hid_log_.clear();
  dt.unhid_log_.clear();
}

}  // namespace tessera::detail
