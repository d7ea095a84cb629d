// Domain classification of a Cdt2: flood fills over the triangles, bounded by (or, for the
// even-odd rule, counting) constrained edges; holes and regions spread from seed points.
#include <cmath>
#include <deque>
#include <string>

#include "kernel/names.hpp"
#include "kernel.hpp"
#include "tessera/error.hpp"

namespace tessera {

namespace {
constexpr detail::Named<DomainRule> kRules[] = {
    {DomainRule::hull, "hull"}, {DomainRule::enclosed, "enclosed"}, {DomainRule::even_odd, "even-odd"}};
}  // namespace

std::optional<DomainRule> parse_domain_rule(std::string_view name) { return detail::parse_named(kRules, name); }
std::string_view domain_rule_name(DomainRule rule) { return detail::name_of(kRules, rule); }
std::vector<std::string_view> domain_rule_names() { return detail::names_of(kRules); }
namespace {

std::string where(double x, double y) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.17g, %.17g)", x, y);
  return text;
}

}  // namespace

void Cdt2::set_domain(const Domain2& domain) {
  for (std::size_t k = 0; k < domain.holes.size() / 2; ++k)
    if (!in_range(domain.holes[2 * k], domain.holes[2 * k + 1]))
      throw SeedError(SeedError::Kind::hole, k, ": the seed point is not finite or outside the kernel's range");
  for (std::size_t k = 0; k < domain.regions.size(); ++k)
    if (!in_range(domain.regions[k].x, domain.regions[k].y) || !std::isfinite(domain.regions[k].attribute) ||
        std::isnan(domain.regions[k].max_area))
      throw SeedError(SeedError::Kind::region, k, ": a value is not finite or outside the kernel's range");
  if (dimension_ < 2 && (!domain.holes.empty() || !domain.regions.empty())) {
    // Collinear or single points: there is no triangle to hold a seed.
    const bool hole = !domain.holes.empty();
    const double x = hole ? domain.holes[0] : domain.regions[0].x, y = hole ? domain.holes[1] : domain.regions[0].y;
    throw SeedError(hole ? SeedError::Kind::hole : SeedError::Kind::region, 0,
                    " at " + where(x, y) + " lies outside the triangulation (the vertices are collinear: there are no triangles)");
  }
  domain_ = domain;
  if (dimension_ < 2) return;
  const std::size_t slots = region_.size();
  Cdt2Kernel kernel(*this);
  auto finite = [&](std::size_t t) { return tds_.tri[3 * t] != kFree && !kernel.is_infinite(static_cast<std::uint32_t>(t)); };
  for (std::size_t t = 0; t < slots; ++t) region_[t] = finite(t) ? 0 : -1;

  std::vector<std::uint32_t> stack;
  // Sets `value` on the triangles reachable from `seed` across unconstrained edges among
  // those for which `enter` holds.
  auto flood = [&](std::uint32_t seed, std::int32_t value, auto&& enter) {
    stack.assign({seed});
    region_[seed] = value;
    while (!stack.empty()) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::size_t s = 3 * std::size_t{t} + i;
        if (constraint_[s] != kNone) continue;
        const std::uint32_t u = tds_.neighbor(t, i);
        if (region_[u] == value || !finite(u) || !enter(u)) continue;
        region_[u] = value;
        stack.push_back(u);
      }
    }
  };

  if (domain.rule == DomainRule::enclosed) {
    for (std::size_t t = 0; t < slots; ++t) {
      if (tds_.tri[3 * t] == kFree || finite(t)) continue;
      const std::uint32_t k = static_cast<std::uint32_t>(tds_.infinite_index(static_cast<std::uint32_t>(t)));
      const std::size_t s = 3 * t + k;  // the hull edge
      const std::uint32_t u = tds_.neighbor(static_cast<std::uint32_t>(t), k);
      if (constraint_[s] == kNone && region_[u] == 0) flood(u, -1, [](std::uint32_t) { return true; });
    }
  } else if (domain.rule == DomainRule::even_odd) {
    // 0-1 breadth-first search: depth = fewest constrained edges crossed from outside.
    std::vector<std::uint32_t> depth(slots, kNone);
    std::deque<std::uint32_t> queue;
    for (std::size_t t = 0; t < slots; ++t)
      if (tds_.tri[3 * t] != kFree && !finite(t)) {
        depth[t] = 0;
        queue.push_back(static_cast<std::uint32_t>(t));
      }
    while (!queue.empty()) {
      const std::uint32_t t = queue.front();
      queue.pop_front();
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::size_t s = 3 * std::size_t{t} + i;
        const std::uint32_t u = tds_.neighbor(t, i);
        if (!finite(u)) continue;
        const std::uint32_t w = constraint_[s] != kNone ? 1 : 0;
        if (depth[t] + w >= depth[u]) continue;
        depth[u] = depth[t] + w;
        if (w == 0) queue.push_front(u);
        else queue.push_back(u);
      }
    }
    for (std::size_t t = 0; t < slots; ++t)
      if (finite(t)) region_[t] = depth[t] % 2 == 1 ? 0 : -1;
  }

  for (std::size_t k = 0; k < domain.holes.size() / 2; ++k) {
    const double p[2] = {domain.holes[2 * k], domain.holes[2 * k + 1]};
    const std::uint32_t t = kernel.locate(p, last_slot_);
    if (!finite(t))
      throw SeedError(SeedError::Kind::hole, k, " at " + where(p[0], p[1]) + " lies outside the triangulation");
    if (region_[t] >= 0) flood(t, -1, [](std::uint32_t) { return true; });
  }
  std::vector<std::uint32_t> stamp(slots, kNone);
  for (std::size_t k = 0; k < domain.regions.size(); ++k) {
    const double p[2] = {domain.regions[k].x, domain.regions[k].y};
    const std::uint32_t t = kernel.locate(p, last_slot_);
    if (!finite(t))
      throw SeedError(SeedError::Kind::region, k, " at " + where(p[0], p[1]) + " lies outside the triangulation");
    if (region_[t] < 0) continue;  // in a hole: nothing to attribute
    // Stamps, not values, mark the visit: a region may meet triangles already carrying its id.
    const std::int32_t value = static_cast<std::int32_t>(k + 1);
    stack.assign({t});
    region_[t] = value;
    stamp[t] = static_cast<std::uint32_t>(k);
    while (!stack.empty()) {
      const std::uint32_t s0 = stack.back();
      stack.pop_back();
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::size_t s = 3 * std::size_t{s0} + i;
        if (constraint_[s] != kNone) continue;
        const std::uint32_t u = tds_.neighbor(s0, i);
        if (stamp[u] == k || region_[u] < 0) continue;
        stamp[u] = static_cast<std::uint32_t>(k);
        region_[u] = value;
        stack.push_back(u);
      }
    }
  }
}

}  // namespace tessera
