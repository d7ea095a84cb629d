// GeoJSON points (RFC 7946): Point and MultiPoint geometries (and, for planar straight-line
// graphs, the rings of Polygon and MultiPolygon), alone or inside Features,
// FeatureCollections and GeometryCollections.
//
// The JSON is first flattened into a tape of nodes in document order (as simdjson does),
// each container knowing where its descendants end, so that members can be looked up in any
// order ("coordinates" may come before "type") without building a tree of allocations.
#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <tuple>

#include "source.hpp"

namespace tessera::io_detail {
namespace {

struct Node {
  enum Kind : std::uint8_t { null, boolean, number, string, array, object };
  std::uint64_t offset;  // where the value starts in the text
  std::uint32_t end;     // array, object: index of the first node after its descendants;
                         // string: byte length of the raw content between the quotes
  Kind kind;
  double value;
};

class Tape {
public:
  explicit Tape(const Source& source) : source_(source), text_(source.text) {
    skip_space();
    value(0);
    skip_space();
    if (pos_ != text_.size()) source_.fail(pos_, "unexpected text after the JSON value");
  }

  const std::vector<Node>& nodes() const noexcept { return nodes_; }
  // The index after node i and its descendants.
  std::uint32_t next(std::uint32_t i) const {
    const Node& n = nodes_[i];
    return n.kind == Node::array || n.kind == Node::object ? n.end : i + 1;
  }
  // The value of member `key` of object i, or nullopt.
  std::optional<std::uint32_t> member(std::uint32_t i, std::string_view key) const {
    for (std::uint32_t k = i + 1; k < nodes_[i].end; k = next(k + 1))
      if (string_equals(k, key)) return k + 1;
    return std::nullopt;
  }
  bool string_equals(std::uint32_t i, std::string_view s) const { return decoded(i) == s; }
  // The content of string node i with its escapes decoded.
  std::string decoded(std::uint32_t i) const {
    const std::string_view raw = text_.substr(nodes_[i].offset + 1, nodes_[i].end);
    std::string out;
    out.reserve(raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] != '\\') {
        out += raw[k];
        continue;
      }
      const char e = raw[++k];
      switch (e) {
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          const unsigned code = static_cast<unsigned>(std::stoul(std::string(raw.substr(k + 1, 4)), nullptr, 16));
          k += 4;
          // Names GeoJSON compares are ASCII; other code points only need to stay unequal.
          if (code < 0x80) out += static_cast<char>(code);
          else out += "\xEF\xBF\xBD";
          break;
        }
        default: out += e;
      }
    }
    return out;
  }

private:
  static constexpr int kMaxDepth = 512;

  void skip_space() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\n' || text_[pos_] == '\t' || text_[pos_] == '\r'))
      ++pos_;
  }
  [[noreturn]] void fail(const std::string& what) const { source_.fail(pos_, what); }
  void expect_more(const char* what) const {
    if (pos_ >= text_.size()) fail(std::string("JSON ends early: expected ") + what);
  }
  std::uint32_t push(Node::Kind kind) {
    if (nodes_.size() >= 0xFFFFFFF0u) fail("JSON too large");
    nodes_.push_back({pos_, 0, kind, 0});
    return static_cast<std::uint32_t>(nodes_.size() - 1);
  }

  void value(int depth) {
    if (depth > kMaxDepth) fail("JSON nested too deeply");
    expect_more("a value");
    const char c = text_[pos_];
    if (c == '{') return container(Node::object, '}', depth);
    if (c == '[') return container(Node::array, ']', depth);
    if (c == '"') return string();
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    for (const auto& [word, kind, truth] : {std::tuple{"true", Node::boolean, 1.0}, std::tuple{"false", Node::boolean, 0.0},
                                            std::tuple{"null", Node::null, 0.0}}) {
      if (literal(word)) {
        nodes_[push(kind)].value = truth;
        pos_ += std::string_view(word).size();
        return;
      }
    }
    if (literal("NaN") || literal("Infinity"))  // written by some JSON libraries, never valid
      fail("not a finite number: '" + std::string(literal("NaN") ? "NaN" : "Infinity") + "'");
    fail(std::string("JSON: unexpected '") + c + "'");
  }
  bool literal(std::string_view word) const { return text_.substr(pos_, word.size()) == word; }

  void container(Node::Kind kind, char close, int depth) {
    const std::uint32_t self = push(kind);
    ++pos_;
    skip_space();
    expect_more(kind == Node::object ? "a member or '}'" : "a value or ']'");
    if (text_[pos_] == close) {
      ++pos_;
    } else {
      for (;;) {
        if (kind == Node::object) {
          expect_more("a member name");
          if (text_[pos_] != '"') fail("JSON: expected a member name in quotes");
          string();
          skip_space();
          expect_more("':'");
          if (text_[pos_] != ':') fail("JSON: expected ':' after the member name");
          ++pos_;
          skip_space();
        }
        value(depth + 1);
        skip_space();
        expect_more(kind == Node::object ? "',' or '}'" : "',' or ']'");
        if (text_[pos_] == ',') {
          ++pos_;
          skip_space();
          continue;
        }
        if (text_[pos_] == close) {
          ++pos_;
          break;
        }
        fail(std::string("JSON: expected ',' or '") + close + "'");
      }
    }
    nodes_[self].end = static_cast<std::uint32_t>(nodes_.size());
  }

  void string() {
    const std::uint32_t self = push(Node::string);
    const std::size_t start = ++pos_;
    for (;;) {
      expect_more("the closing '\"'");
      const char c = text_[pos_];
      if (c == '"') break;
      if (static_cast<unsigned char>(c) < 0x20) fail("JSON: control character in a string");
      if (c == '\\') {
        ++pos_;
        expect_more("an escape");
        const char e = text_[pos_];
        if (e == 'u') {
          for (int k = 1; k <= 4; ++k)
            if (pos_ + static_cast<std::size_t>(k) >= text_.size() || !std::isxdigit(static_cast<unsigned char>(text_[pos_ + static_cast<std::size_t>(k)])))
              fail("JSON: bad \\u escape");
          pos_ += 4;
        } else if (std::string_view("\"\\/bfnrt").find(e) == std::string_view::npos) {
          fail(std::string("JSON: bad escape '\\") + e + "'");
        }
      }
      ++pos_;
    }
    nodes_[self].end = static_cast<std::uint32_t>(pos_ - start);
    ++pos_;
  }

  void number() {
    const std::size_t start = pos_;
    if (text_.substr(pos_, 9) == "-Infinity") fail("not a finite number: '-Infinity'");
    while (pos_ < text_.size() && std::string_view("+-.eE0123456789").find(text_[pos_]) != std::string_view::npos)
      ++pos_;
    const std::string_view token = text_.substr(start, pos_ - start);
    double value = 0;
    const NumberStatus status = parse_number(token, value);
    if (status != NumberStatus::ok) source_.fail(start, number_problem(status, token));
    const std::uint32_t self = push(Node::number);
    nodes_[self].offset = start;
    nodes_[self].value = value;
  }

  const Source& source_;
  std::string_view text_;
  std::size_t pos_ = 0;
  std::vector<Node> nodes_;
};

class GeoJsonPoints {
public:
  GeoJsonPoints(const Source& source, int forced_dimension, Values& values)
      : source_(source), tape_(source), forced_dimension_(forced_dimension), values_(values) {
    object(0);
  }

private:
  const Node& node(std::uint32_t i) const { return tape_.nodes()[i]; }
  [[noreturn]] void fail(std::uint32_t i, const std::string& what) const { source_.fail(node(i).offset, what); }

  std::uint32_t required(std::uint32_t object, std::string_view key, Node::Kind kind, const char* kind_name) {
    const auto m = tape_.member(object, key);
    if (!m) fail(object, "GeoJSON object without \"" + std::string(key) + "\"");
    if (node(*m).kind != kind) fail(*m, "GeoJSON: \"" + std::string(key) + "\" must be " + kind_name);
    return *m;
  }

  void object(std::uint32_t i) {
    if (node(i).kind != Node::object) fail(i, "expected a GeoJSON object");
    const std::uint32_t type_node = required(i, "type", Node::string, "a string");
    const std::string type = tape_.decoded(type_node);
    auto each = [&](std::uint32_t array) {
      for (std::uint32_t k = array + 1; k < node(array).end; k = tape_.next(k)) object(k);
    };
    if (type == "FeatureCollection") {
      each(required(i, "features", Node::array, "an array"));
    } else if (type == "Feature") {
      const auto geometry = tape_.member(i, "geometry");
      if (!geometry) fail(i, "GeoJSON Feature without \"geometry\"");
      if (node(*geometry).kind != Node::null) object(*geometry);  // a null geometry has no point
    } else if (type == "GeometryCollection") {
      each(required(i, "geometries", Node::array, "an array"));
    } else if (type == "Point") {
      const std::uint32_t c = required(i, "coordinates", Node::array, "an array");
      if (node(c).end != c + 1) position(c);  // [] is an empty point
    } else if (type == "MultiPoint") {
      const std::uint32_t c = required(i, "coordinates", Node::array, "an array");
      for (std::uint32_t k = c + 1; k < node(c).end; k = tape_.next(k)) position(k);
    } else if ((type == "Polygon" || type == "MultiPolygon") && values_.rings) {
      const std::uint32_t c = required(i, "coordinates", Node::array, "an array");
      if (type == "Polygon") {
        polygon(c);
      } else {
        for (std::uint32_t k = c + 1; k < node(c).end; k = tape_.next(k)) polygon(k);
      }
    } else if (type == "LineString" || type == "MultiLineString" || type == "Polygon" || type == "MultiPolygon") {
      fail(type_node, "GeoJSON geometry " + type + " holds no points to triangulate (only Point and MultiPoint do)");
    } else {
      fail(type_node, "unknown GeoJSON type '" + type + "'");
    }
  }

  // An array of rings, each an array of positions.
  void polygon(std::uint32_t p) {
    if (node(p).kind != Node::array) fail(p, "GeoJSON: a polygon is an array of rings");
    std::size_t ring = 0;
    for (std::uint32_t r = p + 1; r < node(p).end; r = tape_.next(r)) {
      if (node(r).kind != Node::array) fail(r, "GeoJSON: a ring is an array of positions");
      const std::size_t first = values_.coordinates.size() / 2;
      for (std::uint32_t k = r + 1; k < node(r).end; k = tape_.next(k)) position(k);
      values_.rings->push_back({first, values_.coordinates.size() / 2, node(r).offset, polygons_, ring++});
    }
    ++polygons_;
  }

  void position(std::uint32_t i) {
    if (node(i).kind != Node::array) fail(i, "GeoJSON: a position must be an array of numbers");
    const int count = static_cast<int>(node(i).end - i - 1);
    for (std::uint32_t k = i + 1; k < node(i).end; ++k)
      if (node(k).kind != Node::number) fail(k, "GeoJSON: a position holds numbers only");
    const int width = checked_point_width(source_, node(i).offset, count, forced_dimension_, consistent_, values_,
                                          "position");
    for (int k = 0; k < width; ++k) {
      const Node& v = node(i + 1 + static_cast<std::uint32_t>(k));
      values_.add(v.value, v.offset);
    }
  }

  const Source& source_;
  Tape tape_;
  int forced_dimension_;
  int consistent_ = 0;
  std::size_t polygons_ = 0;
  Values& values_;
};

}  // namespace

void parse_geojson(const Source& source, int forced_dimension, Values& values) {
  GeoJsonPoints(source, forced_dimension, values);
}

}  // namespace tessera::io_detail
