// Regular3: Delaunay3's engine with the power test (the weights filled), and what only
// weighted points have: hidden points, what hides them, weights that change.
#include "tessera/regular3.hpp"

#include <algorithm>
#include <iterator>

#include "engine.hpp"
#include "tessera/error.hpp"

namespace tessera {

Regular3::Regular3(std::span<const double> xyz, std::span<const double> weights, const Delaunay3Options& options)
    : Delaunay3((weights.size() * 3 == xyz.size() || xyz.size() % 3 != 0)
                    ? xyz
                    : throw InputError("weighted points need one weight per point: " + std::to_string(xyz.size() / 3) +
                                       " points, " + std::to_string(weights.size()) + " weights"),
                weights, options) {
  // (With no points the weights are empty too, and the engine is the Delaunay one: the
  // first insertion fills them.)
}

std::vector<std::uint32_t> Regular3::hidden() const {
  std::vector<std::uint32_t> out = hidden_;
  std::sort(out.begin(), out.end());
  return out;
}

bool Regular3::is_hidden(std::uint32_t id) const {
  if (removed(id)) return false;
  const std::uint32_t v = vertex_of_input_[id];
  if (hidden_grid_.made()) return hidden_grid_.hidden(v);
  return std::find(hidden_.begin(), hidden_.end(), v) != hidden_.end();
}

Location3 Regular3::hider_of(std::uint32_t id) const {
  if (!is_hidden(id)) throw InputError("point " + std::to_string(id) + " is not hidden");
  const double* p = point(id);
  return locate(p[0], p[1], p[2]);
}

template <class F>
void Regular3::noting_hidden(F&& operation) {
  // What went into hidden_ and never out of it during the operation (an input that left and
  // came back was hidden before; one that came and left is not hidden after).
  hid_log_.clear();
  unhid_log_.clear();
  operation();
  std::sort(unhid_log_.begin(), unhid_log_.end());
  std::sort(hid_log_.begin(), hid_log_.end());
  hid_log_.erase(std::unique(hid_log_.begin(), hid_log_.end()), hid_log_.end());
  last_hidden_.clear();
  std::set_difference(hid_log_.begin(), hid_log_.end(), unhid_log_.begin(), unhid_log_.end(),
                      std::back_inserter(last_hidden_));
  hid_log_.clear();
  unhid_log_.clear();
}

std::uint32_t Regular3::insert(double x, double y, double z, double w) {
  const double xyz[3] = {x, y, z};
  return insert(std::span<const double>(xyz, 3), std::span<const double>(&w, 1));
}

std::uint32_t Regular3::insert(std::span<const double> xyz, std::span<const double> weights) {
  if (weights.size() * 3 != xyz.size() && xyz.size() % 3 == 0)
    throw InputError("weighted points need one weight per point: " + std::to_string(xyz.size() / 3) + " points, " +
                     std::to_string(weights.size()) + " weights");
  std::uint32_t first = 0;
  noting_hidden([&] { first = append(xyz, weights); });
  return first;
}

void Regular3::remove(std::uint32_t id) {
  noting_hidden([&] { Delaunay3::remove(id); });
}

void Regular3::move(std::uint32_t id, double x, double y, double z) {
  const double xyz[3] = {x, y, z};
  noting_hidden([&] { relocate(id, xyz, nullptr); });
}

void Regular3::set_weight(std::uint32_t id, double w) {
  if (removed(id)) throw InputError("no point " + std::to_string(id) + " to weigh");
  const double* p = point(id);
  const double xyz[3] = {p[0], p[1], p[2]};
  noting_hidden([&] { relocate(id, xyz, &w); });
}

std::uint32_t Regular3::nearest_power_vertex(double x, double y, double z) const { return nearest_vertex(x, y, z); }

Validation validate(const Regular3& rt) {
  const detail::Triangulation3& state = rt.state();
  return state.weights_.empty() ? detail::validate3<InSphere3>(state) : detail::validate3<PowerTest3>(state);
}

}  // namespace tessera
