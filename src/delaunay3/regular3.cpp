// Regular3: Delaunay3's engine with the power test (the weights filled), and what only
// weighted points have: hidden points, what hides them, weights that change.
#include "tessera/regular3.hpp"

#include "../kernel/hidden_points.hpp"
#include "engine.hpp"
#include "tessera/error.hpp"

namespace tessera {

Regular3::Regular3(std::span<const double> xyz, std::span<const double> weights, const Delaunay3Options& options)
    : Delaunay3((detail::check_weight_count(xyz.size(), weights.size(), 3), xyz), weights, options) {
  // (With no points the weights are empty too, and the engine is the Delaunay one: the
  // first insertion fills them.)
}

std::vector<std::uint32_t> Regular3::hidden() const { return detail::sorted_hidden(state()); }

bool Regular3::is_hidden(std::uint32_t id) const { return detail::input_hidden(state(), id); }

Location3 Regular3::hider_of(std::uint32_t id) const {
  if (!is_hidden(id)) throw InputError("point " + std::to_string(id) + " is not hidden");
  const double* p = point(id);
  return locate(p[0], p[1], p[2]);
}

template <class F>
void Regular3::noting_hidden(F&& operation) {
  detail::note_hidden(engine(), last_hidden_, operation);
}

std::uint32_t Regular3::insert(double x, double y, double z, double w) {
  const double xyz[3] = {x, y, z};
  return insert(std::span<const double>(xyz, 3), std::span<const double>(&w, 1));
}

std::uint32_t Regular3::insert(std::span<const double> xyz, std::span<const double> weights) {
  detail::check_weight_count(xyz.size(), weights.size(), 3);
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

const Delaunay3& detail::engine_of(const Regular3& rt) noexcept { return rt; }

}  // namespace tessera
