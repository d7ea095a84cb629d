// The output format registry: names, extensions, and which formats hold which content.
#include <cctype>

#include "tessera/io.hpp"

namespace tessera {
namespace {

using F = OutputFormat;
using C = Content;

struct FormatEntry {
  OutputFormat format;
  std::string_view name;
  std::initializer_list<Content> holds;
};
// The help texts' order. Off, ply and obj of a tetrahedralization are its hull surface.
const FormatEntry kFormats[] = {
    {F::node, "node", {C::triangulation, C::tetrahedralization, C::constrained_triangulation}},
    {F::ele, "ele", {C::triangulation, C::tetrahedralization, C::constrained_triangulation}},
    {F::neigh, "neigh", {C::triangulation, C::tetrahedralization, C::constrained_triangulation}},
    {F::edge, "edge", {C::triangulation, C::graph, C::constrained_triangulation}},
    {F::poly, "poly", {C::constrained_triangulation}},
    {F::face, "face", {C::tetrahedralization}},
    {F::mesh, "mesh", {C::tetrahedralization, C::constrained_triangulation}},
    {F::off, "off", {C::triangulation, C::tetrahedralization, C::cells, C::cells3, C::constrained_triangulation, C::surface}},
    {F::ply, "ply", {C::triangulation, C::tetrahedralization, C::cells, C::cells3, C::constrained_triangulation, C::surface}},
    {F::ply_binary, "ply-binary", {C::triangulation, C::tetrahedralization, C::cells, C::cells3, C::constrained_triangulation, C::surface}},
    {F::obj, "obj", {C::triangulation, C::tetrahedralization, C::cells, C::cells3, C::graph, C::constrained_triangulation, C::surface}},
    {F::vtu, "vtu", {C::triangulation, C::tetrahedralization, C::cells, C::cells3, C::graph, C::constrained_triangulation, C::surface}},
    {F::svg, "svg", {C::triangulation, C::cells, C::graph, C::constrained_triangulation}},
    {F::geojson, "geojson", {C::triangulation, C::cells, C::graph, C::constrained_triangulation}},
    {F::txt, "txt", {C::cells3, C::graph, C::values, C::values_list}},
    {F::asc, "asc", {C::raster}},
    {F::png, "png", {C::raster}},
};

const FormatEntry* entry(OutputFormat format) {
  for (const auto& e : kFormats)
    if (e.format == format) return &e;
  return nullptr;
}

// ".node .ele ..." for messages; ply-binary is a --format name, not an extension.
std::string extensions(Content content) {
  std::string list;
  for (const OutputFormat f : formats_holding(content))
    if (f != F::ply_binary) list += (list.empty() ? "." : " .") + std::string(output_format_name(f));
  return list;
}

}  // namespace

std::optional<OutputFormat> output_format_for(std::string_view path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return std::nullopt;
  std::string ext(path.substr(dot + 1));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "json") return F::geojson;
  if (ext == "ply-binary" || ext == "auto") return std::nullopt;
  return parse_output_format(ext);
}

std::optional<OutputFormat> parse_output_format(std::string_view name) {
  if (name == "auto") return F::automatic;
  for (const auto& e : kFormats)
    if (e.name == name) return e.format;
  return std::nullopt;
}

std::string_view output_format_name(OutputFormat format) {
  const FormatEntry* e = entry(format);
  return e != nullptr ? e->name : "auto";
}

std::span<const OutputFormat> output_formats() {
  static const auto all = [] {
    std::vector<OutputFormat> formats;
    for (const auto& e : kFormats) formats.push_back(e.format);
    return formats;
  }();
  return all;
}

std::string_view content_name(Content content) {
  switch (content) {
    case C::triangulation: return "triangulations";
    case C::tetrahedralization: return "tetrahedralizations";
    case C::cells: return "Voronoi cells";
    case C::cells3: return "3D Voronoi cells";
    case C::graph: return "graphs";
    case C::raster: return "rasters";
    case C::values: return "interpolated values";
    case C::constrained_triangulation: return "constrained triangulations";
    case C::surface: return "surfaces";
    case C::values_list: return "lists of values";
  }
  return "?";
}

bool holds(OutputFormat format, Content content) {
  const FormatEntry* e = entry(format);
  if (e == nullptr) return false;
  for (const Content c : e->holds)
    if (c == content) return true;
  return false;
}

std::vector<OutputFormat> formats_holding(Content content) {
  std::vector<OutputFormat> formats;
  for (const auto& e : kFormats)
    if (holds(e.format, content)) formats.push_back(e.format);
  return formats;
}

OutputFormat output_format(const std::string& path, OutputFormat chosen, Content content) {
  const std::optional<OutputFormat> format = chosen != F::automatic ? chosen : output_format_for(path);
  if (!format)
    throw OutputError(path + ": no output format for this extension (" + std::string(content_name(content)) +
                      ": write one of " + extensions(content) + ")");
  if (!holds(*format, content))
    throw OutputError(path + ": ." + std::string(output_format_name(*format)) + " does not hold " +
                      std::string(content_name(content)) + " (write one of " + extensions(content) + ")");
  return *format;
}

}  // namespace tessera
