// Reading points: the format by extension, the parsers, and the kernel range check placed
// back on the line and column of the offending value.
#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "source.hpp"
#include "tessera/range.hpp"

namespace tessera {
namespace {

std::string lower_extension(std::string_view path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return {};
  std::string ext(path.substr(dot + 1));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void run_parser(PointFormat format, const io_detail::Source& source, int dimension, io_detail::Values& values) {
  switch (format) {
    case PointFormat::node: return io_detail::parse_node(source, dimension, values);
    case PointFormat::geojson: return io_detail::parse_geojson(source, dimension, values);
    case PointFormat::wkt: return io_detail::parse_wkt(source, dimension, values);
    case PointFormat::ply: return io_detail::parse_ply(source, dimension, values);
    case PointFormat::automatic:
    case PointFormat::text: return io_detail::parse_text(source, dimension, values);
  }
}

}  // namespace

PointFormat point_format_for(std::string_view path) {
  const std::string ext = lower_extension(path);
  if (ext == "node") return PointFormat::node;
  if (ext == "geojson" || ext == "json") return PointFormat::geojson;
  if (ext == "wkt") return PointFormat::wkt;
  if (ext == "ply") return PointFormat::ply;
  return PointFormat::text;
}

std::optional<PointFormat> parse_point_format(std::string_view name) {
  if (name == "text" || name == "xy" || name == "xyz" || name == "txt" || name == "csv") return PointFormat::text;
  if (name == "node") return PointFormat::node;
  if (name == "geojson" || name == "json") return PointFormat::geojson;
  if (name == "wkt") return PointFormat::wkt;
  if (name == "ply") return PointFormat::ply;
  if (name == "auto") return PointFormat::automatic;
  return std::nullopt;
}

std::string_view point_format_name(PointFormat format) {
  switch (format) {
    case PointFormat::automatic: return "auto";
    case PointFormat::text: return "text";
    case PointFormat::node: return "node";
    case PointFormat::geojson: return "geojson";
    case PointFormat::wkt: return "wkt";
    case PointFormat::ply: return "ply";
  }
  return "?";
}

std::vector<double> PointSet::xy() const {
  if (dimension == 2) return coordinates;
  std::vector<double> out;
  out.reserve(2 * size());
  for (std::size_t i = 0; i < coordinates.size(); i += static_cast<std::size_t>(dimension)) {
    out.push_back(coordinates[i]);
    out.push_back(coordinates[i + 1]);
  }
  return out;
}

std::vector<double> PointSet::z() const {
  std::vector<double> out;
  if (dimension < 3) return out;
  out.reserve(size());
  for (std::size_t i = 2; i < coordinates.size(); i += static_cast<std::size_t>(dimension)) out.push_back(coordinates[i]);
  return out;
}

PointSet parse_points(std::string_view text, const std::string& name, const ReadOptions& options) {
  if (options.dimension != 0 && options.dimension != 2 && options.dimension != 3)
    throw std::invalid_argument("ReadOptions::dimension must be 0, 2 or 3");
  const io_detail::Source source{io_detail::strip_bom(text), name};
  const PointFormat format = options.format == PointFormat::automatic ? point_format_for(name) : options.format;
  if (std::all_of(source.text.begin(), source.text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
    source.fail(source.text.size(), source.text.empty() ? "no points: the file is empty" : "no points: the file is blank");

  if (options.weights != WeightColumn::none && (format == PointFormat::geojson || format == PointFormat::wkt))
    source.fail(0, "weighted points are read from text, .node and .ply files; " + std::string(point_format_name(format)) +
                       " has no weight column");

  io_detail::Values values;
  values.weight_column = options.weights;
  run_parser(format, source, options.dimension, values);
  if (values.coordinates.empty()) source.fail(source.text.size(), "no points in the file");

  // The range is a property of the whole data set (the spread of magnitudes), so it is
  // checked after parsing; the parse is repeated, recording offsets, only to place a problem.
  if (const auto issue = find_range_issue(values.coordinates, values.dimension, values.weights)) {
    std::vector<std::size_t> offsets, weight_offsets;
    io_detail::Values again;
    again.weight_column = options.weights;
    again.offsets = &offsets;
    again.weight_offsets = &weight_offsets;
    run_parser(format, source, options.dimension, again);
    source.fail((issue->in_weights ? weight_offsets : offsets).at(issue->index), issue->message);
  }
  PointSet result;
  result.coordinates = std::move(values.coordinates);
  result.dimension = values.dimension;
  result.first_index = values.first_index;
  result.weights = std::move(values.weights);
  return result;
}

PointSet read_points(const std::string& path, const ReadOptions& options) {
  const io_detail::FileText file(path);
  return parse_points(file.text(), path, options);
}

}  // namespace tessera
