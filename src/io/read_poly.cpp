// Planar straight-line graphs: Triangle's .poly (and .node + .edge), and the rings of WKT and
// GeoJSON polygons. Every problem is an InputError at its file, line and column.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <string>

#include "source.hpp"
#include "tessera/range.hpp"

namespace tessera {
namespace {

using io_detail::Field;
using io_detail::FileText;
using io_detail::Source;

std::string lower_extension(std::string_view path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return {};
  std::string ext(path.substr(dot + 1));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string sibling(const std::string& path, const char* extension) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  const std::string stem = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? path : path.substr(0, dot);
  return stem + extension;
}

Pslg::Location location(const Source& source, std::size_t offset) {
  const auto at = source.locate(offset);
  return {source.name, at.line, at.column};
}

// One Triangle-style file: numbered records after a header of counts; sections follow each other.
class Records {
public:
  explicit Records(const Source& source) : s_(source) {}
  const Source& source() const { return s_; }
  std::string_view text(const Field& f) const { return s_.text.substr(f.start, f.size); }

  // The next line with a field, or a failure naming what was expected.
  const std::vector<Field>& next(const std::string& expected) {
    if (!io_detail::next_record(s_, pos_, fields_)) s_.fail(s_.text.size(), "expected " + expected + " before the end of the file");
    return fields_;
  }
  bool more() {
    std::size_t probe = pos_;
    std::vector<Field> f;
    return io_detail::next_record(s_, probe, f);
  }
  std::uint64_t count(const Field& f, const std::string& what) const {
    std::uint64_t v = 0;
    if (!io_detail::parse_count(text(f), v))
      s_.fail(f.start, "expected " + what + ", found '" + std::string(text(f).substr(0, 40)) + "'");
    return v;
  }
  std::int64_t integer(const Field& f, const std::string& what) const {
    const std::string_view t = text(f);
    const bool negative = !t.empty() && t[0] == '-';
    std::uint64_t v = 0;
    if (!io_detail::parse_count(negative ? t.substr(1) : t, v) || v > (1ull << 31))
      s_.fail(f.start, "expected " + what + " (an integer), found '" + std::string(t.substr(0, 40)) + "'");
    return negative ? -static_cast<std::int64_t>(v) : static_cast<std::int64_t>(v);
  }
  double number(const Field& f) const {
    double v = 0;
    const io_detail::NumberStatus status = io_detail::parse_number(text(f), v);
    if (status != io_detail::NumberStatus::ok) s_.fail(f.start, io_detail::number_problem(status, text(f)));
    return v;
  }
  // The record number of row `row` of a section numbered from `first`.
  void check_number(const Field& f, std::uint64_t row, std::uint32_t first, const char* what) const {
    const std::uint64_t n = count(f, std::string("the ") + what + " number");
    if (n != first + row)
      s_.fail(f.start, std::string(what) + " number " + std::to_string(n) + " out of sequence (expected " +
                           std::to_string(first + row) + ")");
  }
  void check_fields(const std::vector<Field>& fields, std::size_t least, std::size_t most, const std::string& layout) const {
    if (fields.size() >= least && fields.size() <= most) return;
    const std::size_t at = fields.size() > most ? fields[most].start : fields.back().start + fields.back().size;
    s_.fail(at, "expected " + (least == most ? std::to_string(least) : std::to_string(least) + " to " + std::to_string(most)) +
                    " fields (" + layout + "), found " + std::to_string(fields.size()));
  }
  void header_fields(const std::vector<Field>& fields, std::size_t most, const char* what) const {
    if (fields.size() > most)
      s_.fail(fields[most].start, std::string("a ") + what + " header has at most " + std::to_string(most) + " numbers");
  }

private:
  const Source& s_;
  std::size_t pos_ = 0;
  std::vector<Field> fields_;
};

// Offsets of every coordinate read, to place a range problem afterwards.
struct Placed {
  const Source* source;
  std::size_t offset;
};

// The vertex section of a .poly or a whole .node: "n 2 attributes markers", then the vertices.
void read_vertices(Records& r, Pslg& g, std::vector<Placed>& placed, bool first_section) {
  const auto& header = r.next("the vertex counts (n 2 attributes markers)");
  r.header_fields(header, 4, first_section ? ".poly" : ".node");
  const std::uint64_t n = r.count(header[0], "the number of vertices");
  const std::uint64_t dim = header.size() > 1 ? r.count(header[1], "the dimension") : 2;
  const std::uint64_t attributes = header.size() > 2 ? r.count(header[2], "the number of attributes") : 0;
  const std::uint64_t markers = header.size() > 3 ? r.count(header[3], "the number of boundary markers") : 0;
  if (n == 0 && first_section) return;  // the vertices are in the .node file
  if (dim != 2) r.source().fail(header[1].start, "a planar straight-line graph is 2D, found dimension " + std::to_string(dim));
  if (attributes > 1000) r.source().fail(header[2].start, "too many attributes");
  if (markers > 1) r.source().fail(header[3].start, "the number of boundary markers must be 0 or 1");
  if (n > (1ull << 31)) r.source().fail(header[0].start, "too many vertices");
  const std::size_t width = 3 + attributes + markers;
  const std::string layout = "number, x, y" + (attributes ? ", " + std::to_string(attributes) + " attributes" : std::string()) +
                             (markers ? ", boundary marker" : "");
  g.xy.reserve(2 * static_cast<std::size_t>(std::min<std::uint64_t>(n, 1u << 24)));
  g.attribute_count = static_cast<std::size_t>(attributes);
  for (std::uint64_t row = 0; row < n; ++row) {
    const auto& f = r.next("vertex " + std::to_string(g.first_index + row) + " of " + std::to_string(n));
    if (row == 0) {
      const std::uint64_t first = r.count(f[0], "the vertex number");
      if (first > 1) r.source().fail(f[0].start, "the first vertex number must be 0 or 1");
      g.first_index = static_cast<std::uint32_t>(first);
    }
    r.check_number(f[0], row, g.first_index, "vertex");
    r.check_fields(f, width, width, layout);
    for (int k = 1; k <= 2; ++k) {
      g.xy.push_back(r.number(f[static_cast<std::size_t>(k)]));
      placed.push_back({&r.source(), f[static_cast<std::size_t>(k)].start});
    }
    for (std::size_t k = 0; k < attributes; ++k) g.point_attributes.push_back(r.number(f[3 + k]));
    g.point_markers.push_back(markers ? static_cast<int>(r.integer(f[width - 1], "a boundary marker")) : 0);
  }
}

// A segment section ("m markers", then "number a b [marker]"): of a .poly or a whole .edge.
void read_segments(Records& r, Pslg& g, const char* what) {
  const auto& header = r.next(std::string("the ") + what + " counts (m markers)");
  r.header_fields(header, 2, what);
  const std::uint64_t m = r.count(header[0], std::string("the number of ") + what + "s");
  const std::uint64_t markers = header.size() > 1 ? r.count(header[1], "the number of boundary markers") : 0;
  if (markers > 1) r.source().fail(header[1].start, "the number of boundary markers must be 0 or 1");
  if (m > (1ull << 31)) r.source().fail(header[0].start, std::string("too many ") + what + "s");
  const std::size_t width = markers ? 4 : 3;
  const std::size_t n = g.size();
  for (std::uint64_t row = 0; row < m; ++row) {
    const auto& f = r.next(std::string(what) + " " + std::to_string(g.first_index + row) + " of " + std::to_string(m));
    r.count(f[0], std::string("the ") + what + " number");  // read and not checked, as Triangle does
    r.check_fields(f, width, width, markers ? "number, two endpoints, boundary marker" : "number, two endpoints");
    for (std::size_t k = 1; k <= 2; ++k) {
      const std::uint64_t v = r.count(f[k], "a vertex number");
      if (v < g.first_index || v - g.first_index >= n)
        r.source().fail(f[k].start, std::string(what) + " " + std::to_string(g.first_index + row) + ": endpoint " +
                                        std::to_string(v) + " does not exist (the vertices are numbered " +
                                        std::to_string(g.first_index) + ".." + std::to_string(g.first_index + n - 1) + ")");
      g.segments.push_back(static_cast<std::uint32_t>(v - g.first_index));
    }
    g.segment_markers.push_back(markers ? static_cast<int>(r.integer(f[3], "a boundary marker")) : 0);
  }
}

void check_range(const Pslg& g, const std::vector<Placed>& placed) {
  if (const auto issue = find_range_issue(g.xy, 2)) {
    const Placed& p = placed.at(issue->index);
    p.source->fail(p.offset, issue->message);
  }
}

// The seeds' range: each must fit with the vertices (the kernel checks it again later).
void check_seed(const Records& r, const Pslg& g, const Field& fx, double x, double y) {
  std::vector<double> probe = {x, y};
  double small = 0, large = 0;
  for (const double v : g.xy) {
    const double m = std::abs(v);
    if (m == 0) continue;
    if (small == 0 || m < small) small = m;
    large = std::max(large, m);
  }
  if (small != 0) probe.push_back(small);
  if (large != 0) probe.push_back(large);
  if (const auto issue = find_range_issue(probe, 2)) r.source().fail(fx.start, issue->message);
}

[[noreturn]] void extra_line(Records& r, const char* after) {
  const auto& f = r.next("");
  r.source().fail(f[0].start, std::string("unexpected line after the ") + after);
}

Pslg parse_poly(const Source& source) {
  Pslg g;
  Records r(source);
  std::vector<Placed> placed;
  read_vertices(r, g, placed, true);
  std::unique_ptr<FileText> node_file;
  std::unique_ptr<Source> node_source;
  std::unique_ptr<Records> node_records;
  if (g.xy.empty()) {
    const std::string node = sibling(source.name, ".node");
    node_file = std::make_unique<FileText>(node);
    node_source = std::make_unique<Source>(Source{io_detail::strip_bom(node_file->text()), node});
    node_records = std::make_unique<Records>(*node_source);
    read_vertices(*node_records, g, placed, false);
    if (node_records->more()) extra_line(*node_records, "last vertex (the header announces fewer)");
    if (g.xy.empty()) node_source->fail(0, "no vertices in the .node file");
  }
  check_range(g, placed);
  read_segments(r, g, "segment");
  const auto& hole_header = r.next("the number of holes");
  r.header_fields(hole_header, 1, "hole section");
  const std::uint64_t holes = r.count(hole_header[0], "the number of holes");
  for (std::uint64_t row = 0; row < holes; ++row) {
    const auto& f = r.next("hole " + std::to_string(g.first_index + row) + " of " + std::to_string(holes));
    r.count(f[0], "the hole number");
    r.check_fields(f, 3, 3, "number, x, y");
    const double x = r.number(f[1]), y = r.number(f[2]);
    check_seed(r, g, f[1], x, y);
    g.holes.insert(g.holes.end(), {x, y});
    g.hole_locations.push_back(location(source, f[0].start));
  }
  if (r.more()) {
    const auto& region_header = r.next("the number of regions");
    r.header_fields(region_header, 1, "region section");
    const std::uint64_t regions = r.count(region_header[0], "the number of regions");
    for (std::uint64_t row = 0; row < regions; ++row) {
      const auto& f = r.next("region " + std::to_string(g.first_index + row) + " of " + std::to_string(regions));
      r.count(f[0], "the region number");
      r.check_fields(f, 4, 5, "number, x, y, attribute, maximum area");
      PslgRegion region;
      region.x = r.number(f[1]);
      region.y = r.number(f[2]);
      check_seed(r, g, f[1], region.x, region.y);
      region.attribute = r.number(f[3]);
      // Triangle reads a missing area limit as the attribute's value.
      region.max_area = f.size() == 5 ? r.number(f[4]) : region.attribute;
      g.regions.push_back(region);
      g.region_locations.push_back(location(source, f[0].start));
    }
    if (r.more()) {
      const auto& f = r.next("");
      source.fail(f[0].start, "unexpected line after the region section (a .poly ends with its regions)");
    }
  }
  return g;
}

Pslg parse_node_edge(const Source& source) {
  Pslg g;
  Records r(source);
  std::vector<Placed> placed;
  read_vertices(r, g, placed, false);
  if (r.more()) extra_line(r, "last vertex (the header announces fewer)");
  if (g.xy.empty()) source.fail(0, "no vertices in the .node file");
  check_range(g, placed);
  const std::string edge = sibling(source.name, ".edge");
  std::error_code ec;
  if (!std::filesystem::exists(edge, ec)) return g;
  const FileText file(edge);
  const Source edge_source{io_detail::strip_bom(file.text()), edge};
  Records e(edge_source);
  read_segments(e, g, "edge");
  if (e.more()) extra_line(e, "last edge (the header announces fewer)");
  return g;
}

// WKT and GeoJSON polygons: the rings the parser found, each required closed.
Pslg rings_to_pslg(const Source& source, const io_detail::Values& values, const std::vector<std::size_t>& offsets,
                   const std::vector<io_detail::Ring>& rings) {
  Pslg g;
  g.polygons = true;
  const std::vector<double>& c = values.coordinates;
  std::vector<Placed> placed;
  std::size_t next_point = 0;
  auto add_points = [&](std::size_t end) {
    for (; next_point < end; ++next_point) {
      g.xy.insert(g.xy.end(), {c[2 * next_point], c[2 * next_point + 1]});
      placed.push_back({&source, offsets[2 * next_point]});
      placed.push_back({&source, offsets[2 * next_point + 1]});
      g.point_markers.push_back(0);
    }
  };
  for (const io_detail::Ring& ring : rings) {
    add_points(ring.first);  // free points before the ring
    const std::string name = "ring " + std::to_string(ring.ring + 1) + " of polygon " + std::to_string(ring.polygon + 1);
    const std::size_t count = ring.end - ring.first;
    if (count == 0) source.fail(ring.offset, name + " is empty");
    const double* first = &c[2 * ring.first];
    const double* last = &c[2 * (ring.end - 1)];
    if (count < 2 || first[0] != last[0] || first[1] != last[1])
      source.fail(ring.offset, name + " is not closed: its last position must repeat its first");
    if (count < 4) source.fail(ring.offset, name + " has " + std::to_string(count - 1) + " distinct positions; a ring needs 3");
    const std::uint32_t base = static_cast<std::uint32_t>(g.size());
    add_points(ring.end - 1);
    next_point = ring.end;  // the closing repeat is no vertex of its own
    const std::uint32_t k = static_cast<std::uint32_t>(count - 1);
    for (std::uint32_t i = 0; i < k; ++i) g.segments.insert(g.segments.end(), {base + i, base + (i + 1) % k});
    g.segment_markers.insert(g.segment_markers.end(), k, 0);
  }
  add_points(c.size() / 2);
  if (g.xy.empty()) source.fail(source.text.size(), "no polygons or points in the file");
  check_range(g, placed);
  return g;
}

}  // namespace

Pslg parse_pslg(std::string_view text, const std::string& name) {
  const Source source{io_detail::strip_bom(text), name};
  const std::string ext = lower_extension(name);
  if (std::all_of(source.text.begin(), source.text.end(), [](char ch) { return std::isspace(static_cast<unsigned char>(ch)); }))
    source.fail(source.text.size(), source.text.empty() ? "no vertices: the file is empty" : "no vertices: the file is blank");
  if (ext == "poly") return parse_poly(source);
  if (ext == "node") return parse_node_edge(source);
  if (ext == "wkt" || ext == "geojson" || ext == "json") {
    io_detail::Values values;
    std::vector<std::size_t> offsets;
    std::vector<io_detail::Ring> rings;
    values.offsets = &offsets;
    values.rings = &rings;
    if (ext == "wkt") io_detail::parse_wkt(source, 2, values);
    else io_detail::parse_geojson(source, 2, values);
    return rings_to_pslg(source, values, offsets, rings);
  }
  throw InputError("a planar straight-line graph is read from .poly, .node (+ .edge), .wkt or .geojson, not '." + ext + "'",
                   name, 1, 1);
}

Pslg read_pslg(const std::string& path) {
  const FileText file(path);
  return parse_pslg(file.text(), path);
}

}  // namespace tessera
