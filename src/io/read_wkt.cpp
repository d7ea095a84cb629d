// Well-known text points (OGC Simple Features): POINT and MULTIPOINT (and, for planar
// straight-line graphs, the rings of POLYGON and MULTIPOLYGON), with or without the
// inner parentheses that the standard requires and many writers omit, Z/M/ZM tags, EMPTY,
// GEOMETRYCOLLECTION, an EWKT "SRID=n;" prefix, and any number of geometries in one file.
#include <cctype>
#include <string>

#include "source.hpp"

namespace tessera::io_detail {
namespace {

class WktPoints {
public:
  WktPoints(const Source& source, int forced_dimension, Values& values)
      : source_(source), text_(source.text), forced_dimension_(forced_dimension), values_(values) {
    skip_space();
    while (pos_ < text_.size()) {
      geometry();
      skip_space();
      if (pos_ < text_.size() && (text_[pos_] == ';' || text_[pos_] == ',')) {
        ++pos_;
        skip_space();
      }
    }
  }

private:
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  [[noreturn]] void fail(const std::string& what) const { source_.fail(pos_, what); }

  // The next word, upper-cased, or empty if none starts here.
  std::string peek_word() const {
    std::string word;
    for (std::size_t i = pos_; i < text_.size() && (std::isalpha(static_cast<unsigned char>(text_[i])) || text_[i] == '_'); ++i)
      word += static_cast<char>(std::toupper(static_cast<unsigned char>(text_[i])));
    return word;
  }
  std::string word() {
    skip_space();
    std::string w = peek_word();
    pos_ += w.size();
    return w;
  }
  void expect(char c) {
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != c)
      fail(std::string("WKT: expected '") + c + "'" + (pos_ >= text_.size() ? " before the end" : ""));
    ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool accept_empty() {
    skip_space();
    if (peek_word() != "EMPTY") return false;
    pos_ += 5;
    return true;
  }

  void geometry() {
    const std::size_t start = pos_;
    std::string name = word();
    if (name == "SRID") {  // EWKT: SRID=4326;POINT(...)
      expect('=');
      skip_space();
      while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      expect(';');
      return geometry();
    }
    if (name.empty()) fail("WKT: expected a geometry such as POINT or MULTIPOINT");
    std::string tag;
    for (const char* base : {"GEOMETRYCOLLECTION", "MULTIPOINT", "POINT", "MULTIPOLYGON", "POLYGON"}) {
      const std::string b = base;
      if (name.size() > b.size() && name.compare(0, b.size(), b) == 0 &&
          (name.substr(b.size()) == "Z" || name.substr(b.size()) == "M" || name.substr(b.size()) == "ZM")) {
        tag = name.substr(b.size());
        name = b;
      }
    }
    if (tag.empty()) {
      skip_space();
      const std::string next = peek_word();
      if (next == "Z" || next == "M" || next == "ZM") tag = word();
    }
    measured_ = tag.find('M') != std::string::npos;
    if (name == "GEOMETRYCOLLECTION") {
      if (accept_empty()) return;
      expect('(');
      do geometry();
      while (accept(','));
      expect(')');
    } else if (name == "POINT") {
      if (accept_empty()) return;
      expect('(');
      coordinates();
      expect(')');
    } else if (name == "MULTIPOINT") {
      if (accept_empty()) return;
      expect('(');
      do {
        if (accept_empty()) continue;
        if (accept('(')) {
          coordinates();
          expect(')');
        } else {
          coordinates();
        }
      } while (accept(','));
      expect(')');
    } else if ((name == "POLYGON" || name == "MULTIPOLYGON") && values_.rings) {
      if (accept_empty()) return;
      expect('(');
      if (name == "POLYGON") {
        polygon_rings();
      } else {
        do {
          if (accept_empty()) continue;
          expect('(');
          polygon_rings();
        } while (accept(','));
        expect(')');
      }
    } else {
      pos_ = start;
      skip_space();
      fail("WKT geometry " + name + (values_.rings ? " is neither a polygon nor a point set (POLYGON, MULTIPOLYGON, POINT "
                                                     "and MULTIPOINT are read)"
                                                   : " is not a point set (only POINT and MULTIPOINT are read)"));
    }
  }

  // The rings of one polygon, after its opening parenthesis, up to and with its closing one.
  void polygon_rings() {
    std::size_t ring = 0;
    do {
      skip_space();
      const std::size_t offset = pos_;
      expect('(');
      const std::size_t first = values_.coordinates.size() / 2;
      do coordinates();
      while (accept(','));
      expect(')');
      values_.rings->push_back({first, values_.coordinates.size() / 2, offset, polygons_, ring++});
    } while (accept(','));
    expect(')');
    ++polygons_;
  }

  void coordinates() {
    skip_space();
    const std::size_t start = pos_;
    double numbers[4];
    std::size_t offsets[4];
    int count = 0;
    for (;;) {
      skip_space();
      const std::size_t token_start = pos_;
      while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
             std::string_view("(),;").find(text_[pos_]) == std::string_view::npos)
        ++pos_;
      if (pos_ == token_start) break;
      const std::string_view token = text_.substr(token_start, pos_ - token_start);
      if (count == 4) source_.fail(token_start, "WKT: a point has at most 4 values (x y z m)");
      const NumberStatus status = parse_number(token, numbers[count]);
      if (status != NumberStatus::ok) source_.fail(token_start, number_problem(status, token));
      offsets[count++] = token_start;
    }
    if (count == 0) fail("WKT: expected the coordinates of a point");
    // A measure is the last value; it is no coordinate. Untagged 4-value points are x y z m.
    int kept = count;
    if ((measured_ && count >= 3) || count == 4) --kept;
    const int width = checked_point_width(source_, start, kept, forced_dimension_, consistent_, values_, "point");
    for (int k = 0; k < width; ++k) values_.add(numbers[k], offsets[k]);
  }

  const Source& source_;
  std::string_view text_;
  std::size_t pos_ = 0;
  int forced_dimension_;
  int consistent_ = 0;
  bool measured_ = false;
  std::size_t polygons_ = 0;
  Values& values_;
};

}  // namespace

void parse_wkt(const Source& source, int forced_dimension, Values& values) {
  WktPoints(source, forced_dimension, values);
}

}  // namespace tessera::io_detail
