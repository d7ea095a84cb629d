// Proximity graphs by kind (proximity.hpp): the one place that maps names to graphs.
#include "kernel/names.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/proximity.hpp"

namespace tessera {
namespace {

constexpr detail::Named<GraphKind> kKinds[] = {
    {GraphKind::emst, "emst"}, {GraphKind::rng, "rng"}, {GraphKind::gabriel, "gabriel"},
    {GraphKind::nng, "nng"},   {GraphKind::knn, "knn"}, {GraphKind::delaunay, "delaunay"},
};

template <class Triangulation>
std::vector<Edge> graph_of(const Triangulation& dt, GraphKind kind, std::size_t k) {
  switch (kind) {
    case GraphKind::emst: return euclidean_mst(dt);
    case GraphKind::rng: return relative_neighborhood_graph(dt);
    case GraphKind::gabriel: return gabriel_graph(dt);
    case GraphKind::nng: return nearest_neighbor_graph(dt);
    case GraphKind::knn: return k_nearest_neighbor_graph(dt, k);
    case GraphKind::delaunay: break;
  }
  return delaunay_edges(dt);
}

}  // namespace

std::optional<GraphKind> parse_graph_kind(std::string_view name) { return detail::parse_named(kKinds, name); }
std::string_view graph_kind_name(GraphKind kind) { return detail::name_of(kKinds, kind); }
std::vector<std::string_view> graph_kind_names() { return detail::names_of(kKinds); }

std::vector<Edge> proximity_graph(const Delaunay2& dt, GraphKind kind, std::size_t k) { return graph_of(dt, kind, k); }
std::vector<Edge> proximity_graph(const Delaunay3& dt, GraphKind kind, std::size_t k) { return graph_of(dt, kind, k); }

}  // namespace tessera
