// Alpha shapes read from the filtration: CGAL's classification of each simplex, the
// spectrum, solid components, the optimal alpha and the boundary.
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "shape/alpha_internal.hpp"
#include "tessera/alpha.hpp"
#include "tessera/error.hpp"

namespace tessera {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A run of equal values in the filtration that the spectrum of a mode lists: a simplex of
// it, and how many top simplices are in the complex once the run is.
struct SpectrumEntry {
  std::uint32_t simplex;
  std::size_t tops;
};

}  // namespace

AlphaClass AlphaComplex::classify(int k, std::uint32_t index, double alpha2, AlphaMode mode) const {
  if (k < 0 || k > dimension_ || index >= counts_[k])
    throw std::out_of_range("AlphaComplex::classify: no " + std::to_string(k) + "-simplex " + std::to_string(index));
  const std::uint32_t g = static_cast<std::uint32_t>(offsets_[k] + index);
  if (k == dimension_) return included(g, alpha2) ? AlphaClass::interior : AlphaClass::exterior;
  const std::uint8_t flags = flags_[g];
  if ((flags & detail::kAlphaHull) == 0 && included(max_[g], alpha2)) return AlphaClass::interior;
  if (included(mode == AlphaMode::general ? mid_[g] : mid_top_[g], alpha2)) return AlphaClass::regular;
  if (mode == AlphaMode::general && (flags & detail::kAlphaAttached) == 0 && included(g, alpha2))
    return AlphaClass::singular;
  return AlphaClass::exterior;
}

namespace {

std::vector<SpectrumEntry> spectrum_entries(const AlphaComplex& ac, AlphaMode mode) {
  std::vector<SpectrumEntry> out;
  const auto order = ac.filtration();
  const int top = ac.dimension();
  const std::size_t top0 = top < 0 ? 0 : ac.offset(top);
  std::size_t tops = 0;
  for (std::size_t i = 0; i < order.size();) {
    bool listed = false;
    std::size_t j = i;
    for (; j < order.size() && (j == i || ac.compare(order[j], order[i]) == 0); ++j) {
      const std::uint32_t g = order[j];
      const bool is_top = g >= top0;
      tops += is_top;
      const auto [k, index] = ac.simplex_of(g);
      if (is_top || (mode == AlphaMode::general && !ac.attached(static_cast<int>(k), index))) listed = true;
    }
    if (listed) out.push_back({order[i], tops});
    i = j;
  }
  return out;
}

// The vertex whose cheapest top simplex is the dearest (CGAL's alpha_solid), as the global
// id of that top simplex; kNone for an empty complex.
std::uint32_t solid_simplex(const AlphaComplex& ac, std::span<const std::uint32_t> mid_top) {
  std::uint32_t best = kNone;
  for (std::size_t v = 0; v < ac.count(0); ++v) {
    const std::uint32_t t = mid_top[v];
    if (best == kNone || ac.compare(t, best) > 0) best = t;
  }
  return best;
}

}  // namespace

std::vector<double> AlphaComplex::spectrum(AlphaMode mode) const {
  std::vector<double> out;
  for (const SpectrumEntry& e : spectrum_entries(*this, mode)) out.push_back(reported_[e.simplex]);
  return out;
}

std::size_t AlphaComplex::solid_components(double alpha2) const {
  if (dimension_ < 0) return 0;
  const std::uint32_t top0 = static_cast<std::uint32_t>(offsets_[dimension_]);
  const auto in = std::partition_point(top_order_.begin(), top_order_.end(),
                                       [&](std::uint32_t t) { return included(top0 + t, alpha2); });
  return in == top_order_.begin() ? 0 : components_[static_cast<std::size_t>(in - top_order_.begin()) - 1];
}

double AlphaComplex::alpha_solid() const {
  const std::uint32_t s = solid_simplex(*this, mid_top_);
  return s == kNone ? kInf : reported_[s];
}

double AlphaComplex::optimal_alpha(std::size_t components, AlphaMode mode) const {
  if (components < 1) throw std::invalid_argument("AlphaComplex::optimal_alpha: components must be at least 1");
  const std::uint32_t solid = solid_simplex(*this, mid_top_);
  if (solid == kNone) return kInf;
  for (const SpectrumEntry& e : spectrum_entries(*this, mode)) {
    if (compare(e.simplex, solid) < 0) continue;
    if (components_[e.tops - 1] <= components) return reported_[e.simplex];
  }
  return kInf;
}

double AlphaComplex::optimal_alpha_by_bisection(std::size_t components, AlphaMode mode) const {
  if (components < 1) throw std::invalid_argument("AlphaComplex::optimal_alpha: components must be at least 1");
  const std::uint32_t solid = solid_simplex(*this, mid_top_);
  if (solid == kNone) return kInf;
  const std::vector<SpectrumEntry> entries = spectrum_entries(*this, mode);
  const auto count_at = [&](std::size_t j) { return components_[entries[j].tops - 1]; };
  std::size_t first = 0;
  while (first < entries.size() && compare(entries[first].simplex, solid) < 0) ++first;
  // alpha_solid is a top simplex's value: entries[first] is it.
  if (count_at(first) == components) return reported_[entries[first].simplex];
  std::ptrdiff_t len = static_cast<std::ptrdiff_t>(entries.size() - first) - 1;
  while (len > 0) {
    const std::ptrdiff_t half = len / 2;
    const std::size_t middle = first + static_cast<std::size_t>(half);
    if (count_at(middle) > components) {
      first = middle + 1;
      len = len - half - 1;
    } else {
      len = half;
    }
  }
  if (count_at(first) <= components) return reported_[entries[first].simplex];
  return first + 1 < entries.size() ? reported_[entries[first + 1].simplex] : kInf;
}

AlphaBoundary AlphaComplex::boundary(double alpha2, AlphaMode mode) const {
  AlphaBoundary out;
  if (dimension_ < 1) return out;
  const int k = dimension_ - 1;
  const std::uint32_t top0 = static_cast<std::uint32_t>(offsets_[dimension_]);
  const std::size_t width = std::size_t(k) + 1;
  std::vector<std::uint32_t> singular;
  for (std::uint32_t f = 0; f < counts_[k]; ++f) {
    const AlphaClass c = classify(k, f, alpha2, mode);
    if (c != AlphaClass::regular && c != AlphaClass::singular) continue;
    const std::uint32_t* v = vertices_[k].data() + width * f;
    std::vector<std::uint32_t>& to = c == AlphaClass::regular ? out.facets : singular;
    const std::size_t at = to.size();
    to.insert(to.end(), v, v + width);
    // Facets were listed from a top simplex t, oriented with t behind them (3D: outward
    // normal; 2D: t on the left): turn those whose interior simplex is the other one.
    if (c == AlphaClass::regular && k >= 1 && !included(top0 + (facet_side_[f] >> 2), alpha2))
      std::swap(to[at], to[at + 1]);
  }
  out.regular_facets = out.facets.size() / width;
  out.facets.insert(out.facets.end(), singular.begin(), singular.end());
  if (mode == AlphaMode::general) {
    if (dimension_ == 3)
      for (std::uint32_t e = 0; e < counts_[1]; ++e)
        if (classify(1, e, alpha2, mode) == AlphaClass::singular)
          out.singular_edges.insert(out.singular_edges.end(), &vertices_[1][2 * e], &vertices_[1][2 * e] + 2);
    if (dimension_ >= 2)
      for (std::uint32_t v = 0; v < counts_[0]; ++v)
        if (classify(0, v, alpha2, mode) == AlphaClass::singular) out.singular_vertices.push_back(vertices_[0][v]);
  }
  for (std::uint32_t v = 0; v < counts_[0]; ++v) {
    const AlphaClass c = classify(0, v, alpha2, mode);
    out.vertices_on_boundary += c == AlphaClass::regular || c == AlphaClass::singular;
    out.vertices_inside += c == AlphaClass::interior;
  }
  // Non-manifold places: 3D, edges of more than two boundary triangles; 2D, vertices of
  // more than two boundary edges.
  if (dimension_ >= 2) {
    std::vector<std::uint64_t> keys;
    const std::size_t n = out.facets.size() / width;
    for (std::size_t f = 0; f < n; ++f) {
      const std::uint32_t* v = out.facets.data() + width * f;
      if (dimension_ == 3) {
        for (int i = 0; i < 3; ++i) {
          const std::uint32_t a = v[i], b = v[i == 2 ? 0 : i + 1];
          keys.push_back(std::uint64_t{std::min(a, b)} << 32 | std::max(a, b));
        }
      } else {
        keys.push_back(v[0]);
        keys.push_back(v[1]);
      }
    }
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 0; i < keys.size();) {
      std::size_t j = i;
      while (j < keys.size() && keys[j] == keys[i]) ++j;
      out.non_manifold += j - i > 2;
      i = j;
    }
  }
  return out;
}

}  // namespace tessera
