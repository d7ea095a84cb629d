// Points from PLY files (ascii, binary_little_endian, binary_big_endian): the vertex
// element's x, y and z (z optional), any other properties and elements skipped; weighted
// points from a "weight" (or "radius") property.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/source.hpp"

namespace tessera::io_detail {
namespace {

enum class Encoding { ascii, little, big };

struct Property {
  std::string name;
  int size = 0;               // bytes of a scalar (or of a list's items)
  char kind = 'f';            // 'i' signed, 'u' unsigned, 'f' floating point
  int count_size = 0;         // a list: bytes of its count, else 0
  char count_kind = 'u';
  std::size_t offset = 0;     // where it was declared, for messages
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

// The size and kind of a PLY scalar type; false when it is none.
bool scalar_type(std::string_view name, int& size, char& kind) {
  struct Type {
    const char *a, *b;
    int size;
    char kind;
  };
  static constexpr Type types[] = {{"char", "int8", 1, 'i'},    {"uchar", "uint8", 1, 'u'}, {"short", "int16", 2, 'i'},
                                   {"ushort", "uint16", 2, 'u'}, {"int", "int32", 4, 'i'},   {"uint", "uint32", 4, 'u'},
                                   {"float", "float32", 4, 'f'}, {"double", "float64", 8, 'f'}};
  for (const Type& t : types)
    if (name == t.a || name == t.b) {
      size = t.size;
      kind = t.kind;
      return true;
    }
  return false;
}

// The words of the header line at pos (moving pos past it), with their offsets.
std::vector<Field> header_line(const Source& source, std::size_t& pos) {
  std::vector<Field> words;
  const std::string_view text = source.text;
  while (pos < text.size() && text[pos] != '\n') {
    if (text[pos] == ' ' || text[pos] == '\t' || text[pos] == '\r') {
      ++pos;
      continue;
    }
    const std::size_t start = pos;
    while (pos < text.size() && text[pos] != ' ' && text[pos] != '\t' && text[pos] != '\r' && text[pos] != '\n') ++pos;
    words.push_back({start, pos - start});
  }
  if (pos < text.size()) ++pos;
  return words;
}

double read_binary(const unsigned char* p, int size, char kind, Encoding encoding) {
  unsigned char b[8];
  for (int i = 0; i < size; ++i) b[i] = p[encoding == Encoding::little ? i : size - 1 - i];
  if constexpr (std::endian::native == std::endian::big)
    for (int i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
  switch (size * 4 + (kind == 'f' ? 0 : kind == 'i' ? 1 : 2)) {
    case 4 + 1: return static_cast<std::int8_t>(b[0]);
    case 4 + 2: return b[0];
    case 8 + 1: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case 8 + 2: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case 16 + 1: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case 16 + 2: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case 16: { float v; std::memcpy(&v, b, 4); return v; }
    default: { double v; std::memcpy(&v, b, 8); return v; }
  }
}

}  // namespace

void parse_ply(const Source& source, int forced_dimension, Values& values) {
  const std::string_view text = source.text;
  std::size_t pos = 0;
  const auto word = [&](const Field& f) { return text.substr(f.start, f.size); };
  std::vector<Field> line = header_line(source, pos);
  if (line.size() != 1 || word(line[0]) != "ply") source.fail(0, "a PLY file starts with the line \"ply\"");
  Encoding encoding = Encoding::ascii;
  bool have_format = false, ended = false;
  std::vector<Element> elements;
  while (pos < text.size()) {
    const std::size_t at = pos;
    line = header_line(source, pos);
    if (line.empty()) continue;
    const std::string_view key = word(line[0]);
    if (key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "format") {
      const std::string_view name = line.size() > 1 ? word(line[1]) : "";
      if (name == "ascii") encoding = Encoding::ascii;
      else if (name == "binary_little_endian") encoding = Encoding::little;
      else if (name == "binary_big_endian") encoding = Encoding::big;
      else source.fail(line.size() > 1 ? line[1].start : at, "unknown PLY format \"" + std::string(name) +
                                                                 "\" (ascii, binary_little_endian, binary_big_endian)");
      have_format = true;
    } else if (key == "element") {
      std::uint64_t count = 0;
      if (line.size() != 3 || !parse_count(word(line[2]), count))
        source.fail(at, "an element line is \"element NAME COUNT\"");
      elements.push_back({std::string(word(line[1])), count, {}});
    } else if (key == "property") {
      if (elements.empty()) source.fail(at, "a property before any element");
      Property p;
      p.offset = at;
      const bool list = line.size() == 5 && word(line[1]) == "list";
      if (!(list || line.size() == 3) ||
          (list && !scalar_type(word(line[2]), p.count_size, p.count_kind)) ||
          !scalar_type(word(line[list ? 3 : 1]), p.size, p.kind))
        source.fail(at, "a property line is \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\", with "
                        "the types char uchar short ushort int uint float double (or int8 ... float64)");
      if (list && p.count_kind == 'f') source.fail(line[2].start, "a list's count must be an integer type");
      p.name = std::string(word(line.back()));
      elements.back().properties.push_back(p);
    } else {
      source.fail(at, "unknown PLY header line \"" + std::string(key) + "\"");
    }
  }
  if (!ended) source.fail(text.size(), "the PLY header has no end_header line");
  if (!have_format) source.fail(0, "the PLY header has no format line");

  std::size_t v = 0;
  while (v < elements.size() && elements[v].name != "vertex") ++v;
  if (v == elements.size()) source.fail(0, "the PLY file has no vertex element");
  const Element& vertex = elements[v];
  int ix = -1, iy = -1, iz = -1, iw = -1;
  const char* weight_name = values.weight_column == WeightColumn::radius ? "radius" : "weight";
  for (std::size_t k = 0; k < vertex.properties.size(); ++k) {
    const std::string& name = vertex.properties[k].name;
    const int index = static_cast<int>(k);
    if (name == "x") ix = index;
    else if (name == "y") iy = index;
    else if (name == "z") iz = index;
    else if (values.weighted() && name == weight_name) iw = index;
  }
  if (ix < 0 || iy < 0) source.fail(0, "the PLY vertex element has no x and y properties");
  if (values.weighted() && iw < 0)
    source.fail(0, std::string("weighted points need a vertex property \"") + weight_name + "\" in the PLY file");
  for (const int k : {ix, iy, iz, iw})
    if (k >= 0 && vertex.properties[static_cast<std::size_t>(k)].count_size != 0)
      source.fail(vertex.properties[static_cast<std::size_t>(k)].offset, "a coordinate or weight property is a list");
  const int file_dimension = iz >= 0 ? 3 : 2;
  if (forced_dimension > file_dimension) source.fail(0, "the PLY file holds 2D points, 3D requested");
  values.dimension = forced_dimension != 0 ? forced_dimension : file_dimension;
  const int wanted[3] = {ix, iy, iz};

  std::vector<double> record;
  if (encoding == Encoding::ascii) {
    std::vector<Field> fields;
    // Elements before the vertices: one line per item.
    for (std::size_t e = 0; e < v; ++e)
      for (std::uint64_t i = 0; i < elements[e].count; ++i)
        if (!next_record(source, pos, fields)) source.fail(text.size(), "the file ends inside element " + elements[e].name);
    for (std::uint64_t i = 0; i < vertex.count; ++i) {
      if (!next_record(source, pos, fields))
        source.fail(text.size(), "the header announces " + std::to_string(vertex.count) + " vertices; the file has " +
                                     std::to_string(i));
      if (fields.size() < vertex.properties.size())
        source.fail(fields.back().start, "vertex " + std::to_string(i) + " has " + std::to_string(fields.size()) +
                                             " values, the header declares " +
                                             std::to_string(vertex.properties.size()) + " properties");
      for (int k = 0; k < values.dimension; ++k) {
        const Field& f = fields[static_cast<std::size_t>(wanted[k])];
        double value = 0;
        const NumberStatus status = parse_number(word(f), value);
        if (status != NumberStatus::ok) source.fail(f.start, number_problem(status, word(f)));
        values.add(value, f.start);
      }
      if (iw >= 0) values.add_weight(source, fields[static_cast<std::size_t>(iw)]);
    }
    return;
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const auto need = [&](std::size_t n, const std::string& where) {
    if (text.size() - pos < n) source.fail(text.size(), "the file ends inside " + where);
  };
  // Skips one item of an element (lists have their own lengths).
  const auto skip = [&](const Element& e, const std::string& where) {
    for (const Property& p : e.properties) {
      if (p.count_size == 0) {
        need(static_cast<std::size_t>(p.size), where);
        pos += static_cast<std::size_t>(p.size);
        continue;
      }
      need(static_cast<std::size_t>(p.count_size), where);
      const double n = read_binary(bytes + pos, p.count_size, p.count_kind, encoding);
      pos += static_cast<std::size_t>(p.count_size);
      if (n < 0) source.fail(pos, "a negative list length in " + where);
      const std::size_t length = static_cast<std::size_t>(n) * static_cast<std::size_t>(p.size);
      need(length, where);
      pos += length;
    }
  };
  for (std::size_t e = 0; e < v; ++e)
    for (std::uint64_t i = 0; i < elements[e].count; ++i) skip(elements[e], "element " + elements[e].name);
  std::size_t width = 0;
  for (const Property& p : vertex.properties) width += static_cast<std::size_t>(p.size);
  if (vertex.count > (text.size() - pos) / std::max<std::size_t>(width, 1))
    source.fail(text.size(), "the header announces " + std::to_string(vertex.count) + " vertices of " +
                                 std::to_string(width) + " bytes; the file holds " +
                                 std::to_string((text.size() - pos) / std::max<std::size_t>(width, 1)));
  std::vector<std::size_t> at(vertex.properties.size());
  {
    std::size_t o = 0;
    for (std::size_t k = 0; k < at.size(); ++k) at[k] = o, o += static_cast<std::size_t>(vertex.properties[k].size);
  }
  values.coordinates.reserve(static_cast<std::size_t>(vertex.count) * static_cast<std::size_t>(values.dimension));
  for (std::uint64_t i = 0; i < vertex.count; ++i) {
    for (int k = 0; k < values.dimension + (iw >= 0); ++k) {
      const int index = k < values.dimension ? wanted[k] : iw;
      const Property& p = vertex.properties[static_cast<std::size_t>(index)];
      const std::size_t offset = pos + at[static_cast<std::size_t>(index)];
      const double value = read_binary(bytes + offset, p.size, p.kind, encoding);
      if (!std::isfinite(value))
        source.fail(offset, "vertex " + std::to_string(i) + ": " + p.name + " is " +
                                (std::isnan(value) ? "NaN" : "infinite"));
      if (k < values.dimension) {
        values.add(value, offset);
      } else {
        if (values.weight_column == WeightColumn::radius && (value < 0 || !std::isfinite(value * value)))
          source.fail(offset, "vertex " + std::to_string(i) + (value < 0 ? ": the radius is negative"
                                                                         : ": the radius is too large: its square overflows"));
        values.weights.push_back(values.weight_column == WeightColumn::radius ? value * value : value);
        if (values.weight_offsets) values.weight_offsets->push_back(offset);
      }
    }
    pos += width;
  }
}

}  // namespace tessera::io_detail
