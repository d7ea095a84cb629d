// Regular2: Delaunay2's engine with the power test (the weights filled), and what only
// weighted points have: hidden points, what hides them, weights that change.
#include "tessera/regular2.hpp"

#include "../kernel/hidden_points.hpp"
#include "engine.hpp"
#include "tessera/error.hpp"

namespace tessera {

Regular2::Regular2(std::span<const double> xy, std::span<const double> weights, const Delaunay2Options& options)
    : Delaunay2((detail::check_weight_count(xy.size(), weights.size(), 2), std::vector<double>(xy.begin(), xy.end())),
                weights, options) {}

std::vector<std::uint32_t> Regular2::hidden() const { return detail::sorted_hidden(state()); }

bool Regular2::is_hidden(std::uint32_t id) const { return detail::input_hidden(state(), id); }

Location2 Regular2::hider_of(std::uint32_t id) const {
  if (!is_hidden(id)) throw InputError("point " + std::to_string(id) + " is not hidden");
  return locate(point(id)[0], point(id)[1]);
}

template <class F>
void Regular2::noting_hidden(F&& operation) {
  detail::note_hidden(engine(), last_hidden_, operation);
}

std::uint32_t Regular2::insert(double x, double y, double w) {
  const double xy[2] = {x, y};
  return insert(std::span<const double>(xy, 2), std::span<const double>(&w, 1));
}

std::uint32_t Regular2::insert(std::span<const double> xy, std::span<const double> weights) {
  detail::check_weight_count(xy.size(), weights.size(), 2);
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

const Delaunay2& detail::engine_of(const Regular2& rt) noexcept { return rt; }

}  // namespace tessera
