// Regular2: Delaunay2's engine with the power test (the weights filled), and what only
// weighted points have: hidden points, what hides them, weights that change.
#include "tessera/regular2.hpp"

#include <algorithm>
#include <iterator>

#include "../kernel/hidden_points.hpp"
#include "engine.hpp"
#include "tessera/error.hpp"

namespace tessera {
namespace {

std::span<const double> checked(std::span<const double> xy, std::span<const double> weights) {
  if (xy.size() % 2 == 0 && weights.size() * 2 != xy.size())
    throw InputError("weighted points need one weight per point: " + std::to_string(xy.size() / 2) + " points, " +
                     std::to_string(weights.size()) + " weights");
  return xy;
}

}  // namespace

Regular2::Regular2(std::span<const double> xy, std::span<const double> weights, const Delaunay2Options& options)
    : Delaunay2([&] {
        const std::span<const double> c = checked(xy, weights);
        return std::vector<double>(c.begin(), c.end());
      }(), weights, options) {}

std::vector<std::uint32_t> Regular2::hidden() const {
  std::vector<std::uint32_t> out = hidden_;
  std::sort(out.begin(), out.end());
  return out;
}

bool Regular2::is_hidden(std::uint32_t id) const {
  if (removed(id)) return false;
  const std::uint32_t v = vertex_of_input_[id];
  if (hidden_grid_.made()) return hidden_grid_.hidden(v);
  return std::find(hidden_.begin(), hidden_.end(), v) != hidden_.end();
}

Location2 Regular2::hider_of(std::uint32_t id) const {
  if (!is_hidden(id)) throw InputError("point " + std::to_string(id) + " is not hidden");
  return locate(point(id)[0], point(id)[1]);
}

template <class F>
void Regular2::noting_hidden(F&& operation) {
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

std::uint32_t Regular2::insert(double x, double y, double w) {
  const double xy[2] = {x, y};
  return insert(std::span<const double>(xy, 2), std::span<const double>(&w, 1));
}

std::uint32_t Regular2::insert(std::span<const double> xy, std::span<const double> weights) {
  checked(xy, weights);
  std::uint32_t first = 0;
  noting_hidden([&] { first = append(xy, weights); });
  return first;
}

void Regular2::remove(std::uint32_t id) {
  noting_hidden([&] { Delaunay2::remove(id); });
}

void Regular2::move(std::uint32_t id, double x, double y) {
  const double xy[2] = {x, y};
  noting_hidden([&] { relocate(id, xy, nullptr); });
}

void Regular2::set_weight(std::uint32_t id, double w) {
  if (removed(id)) throw InputError("no point " + std::to_string(id) + " to weigh");
  const double xy[2] = {point(id)[0], point(id)[1]};
  noting_hidden([&] { relocate(id, xy, &w); });
}

Validation validate(const Regular2& rt) {
  const detail::Triangulation2& state = rt.state();
  return state.weights_.empty() ? detail::validate2<InCircle2>(state) : detail::validate2<PowerTest2>(state);
}

}  // namespace tessera
