// Triangle's (and TetGen's) .node and .ele files, as Triangle's documentation describes them:
// a header line of counts, then one numbered record per line, '#' comments anywhere.
#include <string>

#include "source.hpp"
#include "tessera/io.hpp"

namespace tessera::io_detail {
namespace {

std::string_view field_text(const Source& source, const Field& f) { return source.text.substr(f.start, f.size); }

std::uint64_t header_count(const Source& source, const std::vector<Field>& fields, std::size_t k,
                           const char* what, std::uint64_t fallback) {
  if (k >= fields.size()) return fallback;
  std::uint64_t value = 0;
  if (!parse_count(field_text(source, fields[k]), value))
    source.fail(fields[k].start, std::string("expected ") + what + " in the header, found '" +
                                     std::string(field_text(source, fields[k]).substr(0, 40)) + "'");
  return value;
}

struct Header {
  std::vector<Field> fields;
  std::uint64_t count = 0;
};

Header read_header(const Source& source, std::size_t& pos, const char* kind, std::size_t max_fields) {
  Header header;
  if (!next_record(source, pos, header.fields))
    source.fail(source.text.size(), std::string("no header line (a ") + kind + " file starts with its counts)");
  if (header.fields.size() > max_fields)
    source.fail(header.fields[max_fields].start,
                std::string("a ") + kind + " header has at most " + std::to_string(max_fields) + " numbers");
  return header;
}

// Checks one record's number against the sequence that its first record starts.
void check_number(const Source& source, const Field& f, std::uint64_t row, std::uint32_t& first_index,
                  const char* what) {
  std::uint64_t number = 0;
  if (!parse_count(field_text(source, f), number))
    source.fail(f.start, std::string("expected the ") + what + " number, found '" +
                             std::string(field_text(source, f).substr(0, 40)) + "'");
  if (row == 0) {
    if (number > 1) source.fail(f.start, std::string("the first ") + what + " number must be 0 or 1");
    first_index = static_cast<std::uint32_t>(number);
  } else if (number != first_index + row) {
    source.fail(f.start, std::string(what) + " number " + std::to_string(number) + " out of sequence (expected " +
                             std::to_string(first_index + row) + ")");
  }
}

void check_field_count(const Source& source, const std::vector<Field>& fields, std::size_t expected,
                       const std::string& layout) {
  if (fields.size() == expected) return;
  const std::size_t at = fields.size() > expected ? fields[expected].start : fields.back().start + fields.back().size;
  source.fail(at, "expected " + std::to_string(expected) + " fields (" + layout + "), found " +
                      std::to_string(fields.size()));
}

[[noreturn]] void count_mismatch(const Source& source, const Header& header, const char* things,
                                 std::uint64_t found) {
  source.fail(header.fields[0].start, "the header announces " + std::to_string(header.count) + " " + things +
                                          " but the file has " + std::to_string(found));
}

}  // namespace

void parse_node(const Source& source, int forced_dimension, Values& values) {
  std::size_t pos = 0;
  Header header = read_header(source, pos, ".node", 4);
  header.count = header_count(source, header.fields, 0, "the number of points", 0);
  const std::uint64_t dimension = header_count(source, header.fields, 1, "the dimension", 2);
  const std::uint64_t attributes = header_count(source, header.fields, 2, "the number of attributes", 0);
  const std::uint64_t markers = header_count(source, header.fields, 3, "the number of boundary markers", 0);
  if (dimension != 2 && dimension != 3)
    source.fail(header.fields.size() > 1 ? header.fields[1].start : header.fields[0].start,
                "the dimension must be 2 or 3, found " + std::to_string(dimension));
  if (markers > 1) source.fail(header.fields[3].start, "the number of boundary markers must be 0 or 1");
  if (attributes > 1000) source.fail(header.fields[2].start, "too many attributes");
  if (forced_dimension > static_cast<int>(dimension))
    source.fail(header.fields[1].start, "the file holds " + std::to_string(dimension) + "D points, " +
                                            std::to_string(forced_dimension) + "D requested");
  values.dimension = forced_dimension != 0 ? forced_dimension : static_cast<int>(dimension);
  if (values.weighted() && attributes == 0)
    source.fail(header.fields.size() > 2 ? header.fields[2].start : header.fields.back().start + header.fields.back().size,
                "weighted points need an attribute per point (the first is the weight), found none");
  const std::size_t width = 1 + dimension + attributes + markers;
  const std::string layout = "number, " + std::to_string(dimension) + " coordinates" +
                             (attributes ? ", " + std::to_string(attributes) + " attributes" : "") +
                             (markers ? ", 1 boundary marker" : "");
  values.coordinates.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(header.count, 1u << 26)) *
                             static_cast<std::size_t>(values.dimension));

  std::vector<Field> fields;
  std::uint64_t row = 0;
  while (next_record(source, pos, fields)) {
    if (row == header.count)
      source.fail(fields[0].start, "the header announces " + std::to_string(header.count) +
                                       " points; this line is one more");
    check_number(source, fields[0], row, values.first_index, "point");
    check_field_count(source, fields, width, layout);
    for (int k = 1; k <= values.dimension; ++k) {
      const Field& f = fields[static_cast<std::size_t>(k)];
      double value = 0;
      const NumberStatus status = parse_number(field_text(source, f), value);
      if (status != NumberStatus::ok) source.fail(f.start, number_problem(status, field_text(source, f)));
      values.add(value, f.start);
    }
    if (values.weighted()) values.add_weight(source, fields[1 + dimension]);  // the first attribute
    ++row;
  }
  if (row != header.count) count_mismatch(source, header, "points", row);
}

}  // namespace tessera::io_detail

namespace tessera {
using namespace io_detail;

TriangleSet parse_ele(std::string_view text, const std::string& name, std::size_t point_count) {
  const Source source{strip_bom(text), name};
  std::size_t pos = 0;
  Header header = read_header(source, pos, ".ele", 3);
  header.count = header_count(source, header.fields, 0, "the number of triangles", 0);
  const std::uint64_t corners = header_count(source, header.fields, 1, "the number of nodes per triangle", 3);
  const std::uint64_t attributes = header_count(source, header.fields, 2, "the number of attributes", 0);
  if (corners != 3 && corners != 6)
    source.fail(header.fields[1].start, "a triangle has 3 or 6 nodes, found " + std::to_string(corners));
  if (attributes > 1000) source.fail(header.fields[2].start, "too many attributes");
  const std::size_t width = 1 + corners + attributes;
  const std::string layout = "number, " + std::to_string(corners) + " nodes" +
                             (attributes ? ", " + std::to_string(attributes) + " attributes" : "");

  TriangleSet result;
  result.triangles.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(header.count, 1u << 26)) * 3);
  std::vector<Field> fields;
  std::uint64_t row = 0;
  while (next_record(source, pos, fields)) {
    if (row == header.count)
      source.fail(fields[0].start, "the header announces " + std::to_string(header.count) +
                                       " triangles; this line is one more");
    check_number(source, fields[0], row, result.first_index, "triangle");
    check_field_count(source, fields, width, layout);
    for (std::size_t k = 1; k <= 3; ++k) {
      std::uint64_t node = 0;
      if (!parse_count(field_text(source, fields[k]), node))
        source.fail(fields[k].start, "expected a node number, found '" +
                                         std::string(field_text(source, fields[k]).substr(0, 40)) + "'");
      // Triangle numbers nodes from the same base as triangles.
      if (node < result.first_index || node - result.first_index >= point_count)
        source.fail(fields[k].start, "node " + std::to_string(node) + " does not exist (the points are numbered " +
                                         std::to_string(result.first_index) + ".." +
                                         std::to_string(result.first_index + point_count - 1) + ")");
      result.triangles.push_back(static_cast<std::uint32_t>(node - result.first_index));
    }
    ++row;
  }
  if (row != header.count) count_mismatch(source, header, "triangles", row);
  return result;
}

TriangleSet read_ele(const std::string& path, std::size_t point_count) {
  const FileText file(path);
  return parse_ele(file.text(), path, point_count);
}

}  // namespace tessera
