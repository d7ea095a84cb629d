// Readers and writers: every format read, every bad input reported as an InputError at the
// right line and column, every output read back, and writes that never leave a partial file.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include <sys/stat.h>

#include "io/atomic_file.hpp"
#include "io/writers.hpp"
#include "tessera/cdt2.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/io.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera::test {
namespace {

namespace fs = std::filesystem;

PointSet parse(std::string_view text, const std::string& name = "in.xy", int dimension = 0) {
  ReadOptions options;
  options.dimension = dimension;
  return parse_points(text, name, options);
}

// The InputError that parsing `text` throws.
InputError error_of(std::string_view text, const std::string& name = "in.xy", const ReadOptions& options = {}) {
  try {
    parse_points(text, name, options);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << name << ": " << text;
  return InputError("none");
}

#define EXPECT_INPUT_ERROR(text, name, line_, column_, words)                                   \
  do {                                                                                          \
    const InputError e_ = error_of(text, name);                                                 \
    EXPECT_EQ(e_.file(), name);                                                                 \
    EXPECT_EQ(e_.line(), std::size_t{line_}) << e_.what();                                      \
    EXPECT_EQ(e_.column(), std::size_t{column_}) << e_.what();                                  \
    EXPECT_NE(std::string(e_.what()).find(words), std::string::npos) << e_.what();              \
    EXPECT_EQ(std::string(e_.what()).rfind(std::string(name) + ":" + std::to_string(line_) + ":" + \
                                               std::to_string(column_) + ": ", 0), 0u)          \
        << e_.what();                                                                           \
  } while (0)

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class TempDir {
public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("tessera-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

private:
  fs::path path_;
};

// ------------------------------------------------------------------------------- text

TEST(ReadText, WhitespaceCommasCommentsHeaders) {
  const PointSet p = parse("x y\n# a comment\n1 2\n  3\t4  # trailing\n\n5,6\n7 , 8\r\n+9 -1e1\n", "in.xy");
  EXPECT_EQ(p.dimension, 2);
  EXPECT_EQ(p.coordinates, (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, -10}));
  EXPECT_EQ(p.first_index, 0u);
}

TEST(ReadText, CsvWithHeaderAndBom) {
  const PointSet p = parse("\xEF\xBB\xBF\"x\",\"y\",\"z\"\n0.5,1.5,2.5\n-1,0,1e-3\n", "in.csv");
  EXPECT_EQ(p.dimension, 3);
  EXPECT_EQ(p.coordinates, (std::vector<double>{0.5, 1.5, 2.5, -1, 0, 1e-3}));
  EXPECT_EQ(p.xy(), (std::vector<double>{0.5, 1.5, -1, 0}));
  EXPECT_EQ(p.z(), (std::vector<double>{2.5, 1e-3}));
}

TEST(ReadText, CountLineAsInCgalFiles) {
  EXPECT_EQ(parse("2\n1 2 3\n4 5 6\n").size(), 2u);
  EXPECT_INPUT_ERROR("3\n1 2 3\n4 5 6\n", "in.xyz", 1, 1, "announces 3 points but the file has 2");
}

TEST(ReadText, ForcedDimensionKeepsLeadingColumns) {
  const PointSet p = parse("1 2 3 4 5 6\n7 8 9 10 11 12\n", "in.xyz", 3);
  EXPECT_EQ(p.dimension, 3);
  EXPECT_EQ(p.coordinates, (std::vector<double>{1, 2, 3, 7, 8, 9}));
  EXPECT_EQ(parse("1 2 3\n4 5 6\n", "in.xyz", 2).coordinates, (std::vector<double>{1, 2, 4, 5}));
  EXPECT_THROW(parse("1 2\n", "in.xy", 3), InputError);
}

TEST(ReadText, NotFinite) {
  EXPECT_INPUT_ERROR("1 2\n3 nan\n", "in.xy", 2, 3, "not a finite number: 'nan'");
  EXPECT_INPUT_ERROR("1 2\n  inf 4\n", "in.xy", 2, 3, "not a finite number: 'inf'");
  EXPECT_INPUT_ERROR("NaN 1\n", "in.xy", 1, 1, "not a finite number");  // not a header
  EXPECT_INPUT_ERROR("1,-Infinity\n", "in.csv", 1, 3, "not a finite number");
  EXPECT_INPUT_ERROR("1 2\n1e400 0\n", "in.xy", 2, 1, "too large");
  EXPECT_INPUT_ERROR("1 2\n1e-400 0\n", "in.xy", 2, 1, "too small");
}

TEST(ReadText, NonNumeric) {
  EXPECT_INPUT_ERROR("1 2\n3 abc\n", "in.xy", 2, 3, "not a number: 'abc'");
  // A header is only a header before the first data line.
  EXPECT_INPUT_ERROR("x y\n1 2\nx y\n", "in.xy", 3, 1, "not a number: 'x'");
  EXPECT_INPUT_ERROR("1 2\n3 4x\n", "in.xy", 2, 3, "not a number: '4x'");
}

TEST(ReadText, WrongNumberOfColumns) {
  EXPECT_INPUT_ERROR("1 2\n3 4 5\n", "in.xy", 2, 5, "expected 2 values per line");
  EXPECT_INPUT_ERROR("1 2\n3\n", "in.xy", 2, 2, "found 1");
  EXPECT_INPUT_ERROR("1 2 3 4\n", "in.xy", 1, 7, "expected 2 or 3 coordinates");
  EXPECT_INPUT_ERROR("1,,2\n", "in.csv", 1, 3, "empty field");
  EXPECT_INPUT_ERROR("1,2,\n", "in.csv", 1, 4, "empty field");
}

TEST(ReadText, EmptyFile) {
  EXPECT_INPUT_ERROR("", "in.xy", 1, 1, "the file is empty");
  EXPECT_INPUT_ERROR("\n  \n", "in.xy", 3, 1, "blank");
  EXPECT_INPUT_ERROR("# only a comment\n", "in.xy", 2, 1, "no points");
  EXPECT_INPUT_ERROR("x,y\n", "in.csv", 2, 1, "no points");
}

TEST(ReadText, OutOfKernelRange) {
  // 2^459 is the 2D spread limit: 1e-200 next to 1e200 is far beyond it.
  EXPECT_INPUT_ERROR("1e200 0\n0 0\n# x\n5  1e-200\n", "in.xy", 4, 4, "too small next to");
  // Each magnitude alone is fine, and zeros always are.
  EXPECT_NO_THROW(parse("1e-300 0\n0 1e-300\n"));
}

TEST(ReadText, MissingAndUnreadableFiles) {
  try {
    read_points("/nonexistent/dir/points.xy");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/points.xy");
    EXPECT_EQ(e.line(), 1u);
    EXPECT_EQ(e.column(), 1u);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  TempDir dir;
  fs::create_directories(dir / "sub.xy");
  EXPECT_THROW(read_points(dir / "sub.xy"), InputError);
}

TEST(ReadText, ColumnsCountCharactersNotBytes) {
  // "é" is two bytes in UTF-8 but one column.
  const InputError e = error_of(R"({"name":"é","type":"Point","coordinates":[1,NaN]})", "in.geojson");
  EXPECT_EQ(e.line(), 1u);
  EXPECT_EQ(e.column(), 45u);
}

TEST(ReadText, MillionPointsQuickly) {
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  const std::size_t n = 1000000;
#else
  const std::size_t n = 100000;  // sanitized and debug builds are too slow to time
#endif
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::string text;
  text.reserve(n * 40);
  char line[80];
  for (std::size_t i = 0; i < n; ++i) {
    const int len = std::snprintf(line, sizeof line, "%.17g %.17g\n", u(rng), u(rng));
    text.append(line, static_cast<std::size_t>(len));
  }
  const auto start = std::chrono::steady_clock::now();
  const PointSet p = parse(text);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(p.size(), n);
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  // Typically 0.2 s on the project machine; the bound leaves room for a loaded machine.
  EXPECT_LT(seconds, 1.0);
#endif
  RecordProperty("seconds", std::to_string(seconds));
}

// ------------------------------------------------------------------------------- .node

TEST(ReadNode, ZeroAndOneBased) {
  const PointSet a = parse("# comment\n3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n", "in.node");
  EXPECT_EQ(a.first_index, 0u);
  EXPECT_EQ(a.coordinates, (std::vector<double>{0, 0, 1, 0, 0, 1}));
  const PointSet b = parse("3 2 1 1\n1 0 0 7 1\n2 1 0 7 1\n3 0 1 7 0\n", "in.node");
  EXPECT_EQ(b.first_index, 1u);
  EXPECT_EQ(b.coordinates, a.coordinates);
  const PointSet c = parse("2 3\n1 1 2 3\n2 4 5 6\n", "in.node");
  EXPECT_EQ(c.dimension, 3);
  EXPECT_EQ(c.coordinates, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST(ReadNode, CountMismatch) {
  EXPECT_INPUT_ERROR("4 2 0 0\n0 0 0\n1 1 0\n2 0 1\n", "in.node", 1, 1, "announces 4 points but the file has 3");
  EXPECT_INPUT_ERROR("2 2 0 0\n0 0 0\n1 1 0\n2 0 1\n", "in.node", 4, 1, "this line is one more");
}

TEST(ReadNode, BadRecords) {
  EXPECT_INPUT_ERROR("2 2 0 0\n0 0 0\n2 1 0\n", "in.node", 3, 1, "out of sequence");
  EXPECT_INPUT_ERROR("2 2 0 0\n5 0 0\n", "in.node", 2, 1, "must be 0 or 1");
  EXPECT_INPUT_ERROR("2 2 0 0\n0 0 0\n1 1\n", "in.node", 3, 4, "expected 3 fields");
  EXPECT_INPUT_ERROR("2 2 0 1\n0 0 0 1\n1 1 0 0 9\n", "in.node", 3, 9, "expected 4 fields");
  EXPECT_INPUT_ERROR("2 2 0 0\n0 0 0\n1 nan 0\n", "in.node", 3, 3, "not a finite number");
  EXPECT_INPUT_ERROR("2 2 0 0\n0 0 0\n1 x 0\n", "in.node", 3, 3, "not a number");
  EXPECT_INPUT_ERROR("2 4 0 0\n", "in.node", 1, 3, "dimension must be 2 or 3");
  EXPECT_INPUT_ERROR("two 2 0 0\n", "in.node", 1, 1, "number of points");
  EXPECT_INPUT_ERROR("0 2 0 0\n", "in.node", 2, 1, "no points");
  EXPECT_INPUT_ERROR("2 2 0 0\n0 1e300 0\n1 1e-300 0\n", "in.node", 3, 3, "too small next to");
}

// ------------------------------------------------------------------------------- weights

PointSet parse_weighted(std::string_view text, const std::string& name, WeightColumn column = WeightColumn::weight,
                        int dimension = 0) {
  ReadOptions options;
  options.weights = column;
  options.dimension = dimension;
  return parse_points(text, name, options);
}

#define EXPECT_WEIGHTED_ERROR(text, name, kind, line_, column_, words)                        \
  do {                                                                                         \
    ReadOptions options_;                                                                      \
    options_.weights = kind;                                                                   \
    const InputError e_ = error_of(text, name, options_);                                     \
    EXPECT_EQ(e_.line(), std::size_t{line_}) << e_.what();                                     \
    EXPECT_EQ(e_.column(), std::size_t{column_}) << e_.what();                                 \
    EXPECT_NE(std::string(e_.what()).find(words), std::string::npos) << e_.what();             \
  } while (0)

TEST(ReadWeights, TextColumnsAfterTheCoordinates) {
  const PointSet a = parse_weighted("x y w\n1 2 0.5\n3 4 -1\n", "in.xy");
  EXPECT_EQ(a.dimension, 2);
  EXPECT_EQ(a.coordinates, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(a.weights, (std::vector<double>{0.5, -1}));
  const PointSet b = parse_weighted("1 2 3 0.25\n4 5 6 0\n", "in.xyz");
  EXPECT_EQ(b.dimension, 3);
  EXPECT_EQ(b.weights, (std::vector<double>{0.25, 0}));
  // Radii are squared; a forced dimension takes the weight right after the coordinates.
  EXPECT_EQ(parse_weighted("1 2 3 0.5\n", "in.xyz", WeightColumn::radius).weights, (std::vector<double>{0.25}));
  const PointSet c = parse_weighted("1 2 3 9 9\n", "in.xyz", WeightColumn::weight, 2);
  EXPECT_EQ(c.coordinates, (std::vector<double>{1, 2}));
  EXPECT_EQ(c.weights, (std::vector<double>{3}));
  // Without the option no weights are read.
  EXPECT_TRUE(parse("1 2 3\n").weights.empty());
}

TEST(ReadWeights, NodeFirstAttribute) {
  const PointSet p = parse_weighted("2 3 2 1\n1 0 0 0 0.5 7 1\n2 1 1 1 0.75 7 0\n", "in.node");
  EXPECT_EQ(p.dimension, 3);
  EXPECT_EQ(p.weights, (std::vector<double>{0.5, 0.75}));
  EXPECT_WEIGHTED_ERROR("2 2 0 0\n0 0 0\n1 1 0\n", "in.node", WeightColumn::weight, 1, 5, "need an attribute");
  EXPECT_WEIGHTED_ERROR("2 2\n0 0 0\n1 1 0\n", "in.node", WeightColumn::weight, 1, 4, "need an attribute");
  EXPECT_WEIGHTED_ERROR("1 2 1\n0 0 0 nan\n", "in.node", WeightColumn::weight, 2, 7, "not a finite number");
}

TEST(ReadWeights, BadWeights) {
  const auto w = WeightColumn::weight, r = WeightColumn::radius;
  EXPECT_WEIGHTED_ERROR("1 2 0.5\n3 4 nan\n", "in.xy", w, 2, 5, "not a finite number: 'nan'");
  EXPECT_WEIGHTED_ERROR("1 2 0.5\n3 4 inf\n", "in.xy", w, 2, 5, "not a finite number");
  EXPECT_WEIGHTED_ERROR("1 2 0.5\n3 4 x\n", "in.xy", w, 2, 5, "not a number: 'x'");
  // A missing weight column: the first line fixes 2 coordinates and a weight.
  EXPECT_WEIGHTED_ERROR("1 2 0.5\n3 4\n", "in.xy", w, 2, 4, "found 1");
  EXPECT_WEIGHTED_ERROR("1 2\n", "in.xy", w, 1, 4, "coordinates per line before its weight, found 1");
  EXPECT_WEIGHTED_ERROR("0.5\n", "in.xy", w, 1, 4, "then the weight");
  // An extra column.
  EXPECT_WEIGHTED_ERROR("1 2 0.5\n3 4 5 6\n", "in.xy", w, 2, 5, "expected 2 values per line before its weight");
  EXPECT_WEIGHTED_ERROR("1 2 3 4 5 6\n", "in.xy", w, 1, 7, "expected 2 or 3 coordinates");
  // Radii: negative, or overflowing when squared; weights whose root leaves the range.
  EXPECT_WEIGHTED_ERROR("1 2 0.5\n3 4 -0.5\n", "in.xy", r, 2, 5, "negative");
  EXPECT_WEIGHTED_ERROR("1 2 1e200\n", "in.xy", r, 1, 5, "its square overflows");
  EXPECT_WEIGHTED_ERROR("1 2 0.5\n3 4 1e-300\n", "in.xy", w, 2, 5, "too small next to");
  // GeoJSON and WKT carry no weights.
  EXPECT_WEIGHTED_ERROR("POINT (1 2)", "in.wkt", w, 1, 1, "no weight column");
}

// ------------------------------------------------------------------------------- GeoJSON

TEST(ReadGeoJson, FeaturesAndGeometries) {
  const std::string text = R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "a"}, "geometry": {"type": "Point", "coordinates": [1, 2]}},
    {"type": "Feature", "properties": null, "geometry": null},
    {"geometry": {"coordinates": [[3, 4], [5.5, -6e0]], "type": "MultiPoint"}, "type": "Feature"},
    {"type": "Feature", "geometry": {"type": "GeometryCollection", "geometries": [
       {"type": "Point", "coordinates": [7, 8]}]}}
  ]})";
  const PointSet p = parse(text, "in.geojson");
  EXPECT_EQ(p.dimension, 2);
  EXPECT_EQ(p.coordinates, (std::vector<double>{1, 2, 3, 4, 5.5, -6, 7, 8}));
  EXPECT_EQ(parse(R"({"type":"MultiPoint","coordinates":[[1,2,3],[4,5,6]]})", "x.json").dimension, 3);
  EXPECT_EQ(parse(R"({"type":"MultiPoint","coordinates":[[1,2,3],[4,5,6]]})", "x.json", 2).coordinates,
            (std::vector<double>{1, 2, 4, 5}));
  // Escaped member names are names too.
  EXPECT_EQ(parse(R"({"typ\u0065":"Point","coordinates":[1,2]})", "x.geojson").size(), 1u);
}

TEST(ReadGeoJson, Errors) {
  EXPECT_INPUT_ERROR("{\"type\": \"Point\",\n \"coordinates\": [1, NaN]}", "in.geojson", 2, 21, "not a finite number");
  EXPECT_INPUT_ERROR("{\"type\": \"Point\", \"coordinates\": [1, 1e999]}", "in.geojson", 1, 38, "too large");
  EXPECT_INPUT_ERROR("{\"type\": \"Polygon\", \"coordinates\": []}", "in.geojson", 1, 10, "only Point and MultiPoint");
  EXPECT_INPUT_ERROR("{\"type\": \"MultiPoint\", \"coordinates\": [[1, 2], [3, 4, 5]]}", "in.geojson", 1, 48,
                     "expected 2 values per position");
  EXPECT_INPUT_ERROR("{\"type\": \"Point\", \"coordinates\": [1, \"2\"]}", "in.geojson", 1, 38, "numbers only");
  EXPECT_INPUT_ERROR("{\"coordinates\": [1, 2]}", "in.geojson", 1, 1, "without \"type\"");
  EXPECT_INPUT_ERROR("{\"type\": \"Point\" \"coordinates\": [1, 2]}", "in.geojson", 1, 18, "expected ','");
  EXPECT_INPUT_ERROR("{\"type\": \"Point\", \"coordinates\": [1, 2]", "in.geojson", 1, 40, "ends early");
  EXPECT_INPUT_ERROR("{\"type\": \"FeatureCollection\", \"features\": []}", "in.geojson", 1, 46, "no points");
  EXPECT_INPUT_ERROR("{\"type\":\"MultiPoint\",\"coordinates\":[[1e200,0],\n[1e-200,0]]}", "in.geojson", 2, 2,
                     "too small next to");
}

// ------------------------------------------------------------------------------- WKT

TEST(ReadWkt, PointsAndMultiPoints) {
  EXPECT_EQ(parse("MULTIPOINT (1 2, 3 4)", "in.wkt").coordinates, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(parse("MULTIPOINT ((1 2), (3 4))", "in.wkt").coordinates, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(parse("point(1 2)\nPOINT (3 4)\nPOINT EMPTY\nMULTIPOINT EMPTY", "in.wkt").coordinates,
            (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(parse("MULTIPOINT Z ((1 2 3), (4 5 6))", "in.wkt").dimension, 3);
  EXPECT_EQ(parse("MULTIPOINT M (1 2 9, 3 4 9)", "in.wkt").coordinates, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(parse("POINTZM (1 2 3 4)", "in.wkt").coordinates, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(parse("SRID=4326;GEOMETRYCOLLECTION (POINT (1 2), MULTIPOINT (3 4, 5 6))", "in.wkt").size(), 3u);
}

TEST(ReadWkt, Errors) {
  EXPECT_INPUT_ERROR("MULTIPOINT (1 2,\n 3 nan)", "in.wkt", 2, 4, "not a finite number");
  EXPECT_INPUT_ERROR("MULTIPOINT (1 2, 3 x)", "in.wkt", 1, 20, "not a number");
  EXPECT_INPUT_ERROR("LINESTRING (1 2, 3 4)", "in.wkt", 1, 1, "not a point set");
  EXPECT_INPUT_ERROR("MULTIPOINT (1 2, 3 4", "in.wkt", 1, 21, "expected ')'");
  EXPECT_INPUT_ERROR("MULTIPOINT (1 2, 3 4 5)", "in.wkt", 1, 18, "expected 2 values per point");
  EXPECT_INPUT_ERROR("POINT EMPTY", "in.wkt", 1, 12, "no points");
}

// A binary PLY: a header, then raw values of `type`s in `order` (little or big endian).
std::string binary_ply(bool little, const std::string& header, const std::vector<std::pair<char, double>>& values) {
  std::string out = "ply\nformat " + std::string(little ? "binary_little_endian" : "binary_big_endian") + " 1.0\n" +
                    header + "end_header\n";
  for (const auto& [type, value] : values) {
    unsigned char b[8];
    std::size_t n = 0;
    if (type == 'd') {
      std::memcpy(b, &value, 8), n = 8;
    } else if (type == 'f') {
      const float f = static_cast<float>(value);
      std::memcpy(b, &f, 4), n = 4;
    } else if (type == 'i') {
      const std::int32_t i = static_cast<std::int32_t>(value);
      std::memcpy(b, &i, 4), n = 4;
    } else {
      b[0] = static_cast<unsigned char>(value), n = 1;
    }
    if (!little) std::reverse(b, b + n);  // the test host is little-endian
    out.append(reinterpret_cast<const char*>(b), n);
  }
  return out;
}

TEST(ReadPly, AsciiAndBinaryBothEndians) {
  const std::string ascii = "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 2\nproperty float x\n"
                            "property float y\nproperty float z\nproperty uchar red\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n1 2 3 255\n4.5 5 6 0\n3 0 1 1\n";
  EXPECT_EQ(parse(ascii, "in.ply").coordinates, (std::vector<double>{1, 2, 3, 4.5, 5, 6}));
  EXPECT_EQ(parse(ascii, "in.ply", 2).coordinates, (std::vector<double>{1, 2, 4.5, 5}));
  // An element before the vertices (with a list) is skipped; doubles, floats, normals.
  const std::string header = "element camera 1\nproperty list uchar int ids\nelement vertex 2\nproperty double x\n"
                             "property double y\nproperty double z\nproperty float nx\n";
  const std::vector<std::pair<char, double>> body = {{'u', 2}, {'i', 7}, {'i', 8}, {'d', 0.1}, {'d', -2}, {'d', 1e30},
                                                     {'f', 1},  {'d', 3}, {'d', 4}, {'d', 5}, {'f', 0}};
  for (const bool little : {true, false}) {
    const PointSet p = parse(binary_ply(little, header, body), "in.ply");
    EXPECT_EQ(p.dimension, 3);
    EXPECT_EQ(p.coordinates, (std::vector<double>{0.1, -2, 1e30, 3, 4, 5}));
  }
  // 2D: no z. Weighted: the "weight" (or "radius") property.
  ReadOptions weighted;
  weighted.weights = WeightColumn::radius;
  const std::string two = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                          "property float radius\nend_header\n1 2 3\n";
  const PointSet w = parse_points(two, "in.ply", weighted);
  EXPECT_EQ(w.dimension, 2);
  EXPECT_EQ(w.weights, std::vector<double>{9});
}

TEST(ReadPly, Errors) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nend_header\n";
  EXPECT_INPUT_ERROR(head + "1 2\n3 nan\n", "in.ply", 8, 3, "not a finite number");
  EXPECT_INPUT_ERROR(head + "1 2\n", "in.ply", 8, 1, "announces 2 vertices");
  EXPECT_INPUT_ERROR("plyx\n", "in.ply", 1, 1, "starts with the line");
  EXPECT_INPUT_ERROR("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n1\n", "in.ply", 5, 1,
                     "unknown PLY header line");
  EXPECT_INPUT_ERROR("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n", "in.ply", 1, 1,
                     "no x and y");
  EXPECT_INPUT_ERROR("ply\nformat text 1.0\n", "in.ply", 2, 8, "unknown PLY format");
  EXPECT_INPUT_ERROR("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\n", "in.ply", 4, 1, "a property line");
  const std::string header = "element vertex 2\nproperty double x\nproperty double y\n";
  const double nan = std::nan("");
  const InputError e = error_of(binary_ply(true, header, {{'d', 1}, {'d', 2}, {'d', 3}, {'d', nan}}), "in.ply");
  EXPECT_NE(std::string(e.what()).find("vertex 1: y is NaN"), std::string::npos) << e.what();
  const InputError t = error_of(binary_ply(true, header, {{'d', 1}, {'d', 2}, {'d', 3}}), "in.ply");
  EXPECT_NE(std::string(t.what()).find("announces 2 vertices of 16 bytes; the file holds 1"), std::string::npos)
      << t.what();
  ReadOptions weighted;
  weighted.weights = WeightColumn::weight;
  EXPECT_THROW(parse_points(head + "1 2\n3 4\n", "in.ply", weighted), InputError);  // no weight property
}

TEST(ReadPoints, FormatByExtensionOrOption) {
  EXPECT_EQ(point_format_for("a/b.NODE"), PointFormat::node);
  EXPECT_EQ(point_format_for("x.geojson"), PointFormat::geojson);
  EXPECT_EQ(point_format_for("x.wkt"), PointFormat::wkt);
  EXPECT_EQ(point_format_for("scan.PLY"), PointFormat::ply);
  EXPECT_EQ(point_format_for("dir.node/x"), PointFormat::text);
  EXPECT_EQ(point_format_for("x.csv"), PointFormat::text);
  ReadOptions options;
  options.format = PointFormat::wkt;
  EXPECT_EQ(parse_points("POINT (1 2)", "points.txt", options).size(), 1u);
  EXPECT_EQ(parse_point_format("csv"), PointFormat::text);
  EXPECT_FALSE(parse_point_format("shp"));
}

// ------------------------------------------------------------------------------- .ele

TEST(ReadEle, NumbersFromTheFilesBase) {
  const TriangleSet a = parse_ele("2 3 0\n0 0 1 2\n1 2 1 3\n", "t.ele", 4);
  EXPECT_EQ(a.first_index, 0u);
  EXPECT_EQ(a.triangles, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
  const TriangleSet b = parse_ele("# Triangle -z off\n1 6 1\n1 1 2 3 4 4 4 0.5\n", "t.ele", 4);
  EXPECT_EQ(b.first_index, 1u);
  EXPECT_EQ(b.triangles, (std::vector<std::uint32_t>{0, 1, 2}));
  auto located = [](std::string_view text, std::size_t line, std::size_t column, const char* words) {
    try {
      parse_ele(text, "t.ele", 4);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.column(), column) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  located("1 3 0\n0 0 1 4\n", 2, 7, "node 4 does not exist");
  located("2 3 0\n0 0 1 2\n", 1, 1, "announces 2 triangles but the file has 1");
  located("1 3 0\n0 0 1\n", 2, 6, "expected 4 fields");
}

// ------------------------------------------------------------------------------- writers

// A small triangulation with a duplicate, z values, and a 1-based numbering.
struct Sample {
  std::vector<double> xy = {0, 0, 2, 0, 2, 2, 0, 2, 1, 1.25, 2, 0};
  std::vector<double> z = {0.5, 1, 1.5, 2, 2.5, 1};
  Delaunay2 dt{xy};
};

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}
std::vector<std::vector<std::string>> records(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(words_of(line));
  return out;
}

TEST(WriteTriangle, RoundTripsThroughTheReaders) {
  const Sample s;
  ASSERT_EQ(s.dt.triangle_count(), 4u);
  TempDir dir;
  for (std::uint32_t base : {0u, 1u}) {
    WriteOptions options;
    options.first_index = base;
    write_triangulation(dir / "t.node", s.dt, options);
    write_triangulation(dir / "t.ele", s.dt, options);
    write_triangulation(dir / "t.neigh", s.dt, options);
    write_triangulation(dir / "t.edge", s.dt, options);

    const PointSet nodes = read_points(dir / "t.node");
    EXPECT_EQ(nodes.coordinates, s.xy);  // shortest round-trip decimals: exact
    EXPECT_EQ(nodes.first_index, base);
    const TriangleSet ele = read_ele(dir / "t.ele", nodes.size());
    EXPECT_EQ(ele.triangles, s.dt.triangles());
    EXPECT_EQ(ele.first_index, base);

    const auto neigh = records(slurp(dir / "t.neigh"));
    const auto nb = s.dt.neighbors();
    ASSERT_EQ(neigh.size(), 1 + nb.size() / 3);
    EXPECT_EQ(neigh[0], (std::vector<std::string>{"4", "3"}));
    for (std::size_t t = 0; t < nb.size() / 3; ++t)
      for (std::size_t i = 0; i < 3; ++i)
        EXPECT_EQ(neigh[1 + t][1 + i], nb[3 * t + i] == kNone ? "-1" : std::to_string(nb[3 * t + i] + base));

    // e = 3n - 3 - k with the 5 distinct points and the 4 hull vertices; markers on the hull.
    const auto edges = records(slurp(dir / "t.edge"));
    ASSERT_EQ(edges.size(), 1u + 8u);
    EXPECT_EQ(edges[0], (std::vector<std::string>{"8", "1"}));
    EXPECT_EQ(std::count_if(edges.begin() + 1, edges.end(), [](const auto& r) { return r[3] == "1"; }), 4);
    EXPECT_EQ(edges[1][0], std::to_string(base));
  }
  // The duplicate (input 5) is in .node, unused, and not on the hull.
  const auto node = records(slurp(dir / "t.node"));
  EXPECT_EQ(node[0], (std::vector<std::string>{"6", "2", "0", "1"}));
  EXPECT_EQ(node[6].back(), "0");
  EXPECT_EQ(node[5].back(), "0");  // the inner point
  EXPECT_EQ(node[1].back(), "1");
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"t.edge", "t.ele", "t.neigh", "t.node"}));  // no temporaries
}

TEST(WriteTriangle, HeightsBecomeAnAttribute) {
  const Sample s;
  TempDir dir;
  WriteOptions options;
  options.z = s.z;
  write_triangulation(dir / "t.node", s.dt, options);
  const PointSet back = read_points(dir / "t.node");
  EXPECT_EQ(back.dimension, 2);
  EXPECT_EQ(records(slurp(dir / "t.node"))[0], (std::vector<std::string>{"6", "2", "1", "1"}));
  EXPECT_EQ(records(slurp(dir / "t.node"))[1], (std::vector<std::string>{"0", "0", "0", "0.5", "1"}));
}

TEST(WriteMesh, OffObjPlyVtu) {
  const Sample s;
  TempDir dir;
  WriteOptions options;
  options.z = s.z;
  const auto tri = s.dt.triangles();
  for (const char* name : {"m.off", "m.obj", "m.ply", "m.vtu"}) write_triangulation(dir / name, s.dt, options);

  const auto off = records(slurp(dir / "m.off"));
  EXPECT_EQ(off[0], (std::vector<std::string>{"OFF"}));
  EXPECT_EQ(off[1], (std::vector<std::string>{"6", "4", "0"}));
  EXPECT_EQ(off[2 + 4], (std::vector<std::string>{"1", "1.25", "2.5"}));
  for (std::size_t t = 0; t < 4; ++t)
    EXPECT_EQ(off[8 + t], (std::vector<std::string>{"3", std::to_string(tri[3 * t]), std::to_string(tri[3 * t + 1]),
                                                    std::to_string(tri[3 * t + 2])}));

  const auto obj = records(slurp(dir / "m.obj"));
  ASSERT_EQ(obj.size(), 10u);
  EXPECT_EQ(obj[0], (std::vector<std::string>{"v", "0", "0", "0.5"}));
  EXPECT_EQ(obj[6], (std::vector<std::string>{"f", std::to_string(tri[0] + 1), std::to_string(tri[1] + 1),
                                              std::to_string(tri[2] + 1)}));

  const auto ply = records(slurp(dir / "m.ply"));
  EXPECT_EQ(ply[1], (std::vector<std::string>{"format", "ascii", "1.0"}));
  const auto end = std::find(ply.begin(), ply.end(), std::vector<std::string>{"end_header"});
  ASSERT_NE(end, ply.end());
  EXPECT_EQ(ply.end() - end - 1, 10);
  EXPECT_EQ(*(end + 7), (std::vector<std::string>{"3", std::to_string(tri[0]), std::to_string(tri[1]),
                                                  std::to_string(tri[2])}));

  const std::string vtu = slurp(dir / "m.vtu");
  EXPECT_NE(vtu.find("NumberOfPoints=\"6\" NumberOfCells=\"4\""), std::string::npos);
  EXPECT_NE(vtu.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_EQ(std::count(vtu.begin(), vtu.end(), '\n') > 20, true);
}

TEST(WriteMesh, BinaryPly) {
  const Sample s;
  TempDir dir;
  WriteOptions options;
  options.format = OutputFormat::ply_binary;
  write_triangulation(dir / "m.ply", s.dt, options);
  const std::string data = slurp(dir / "m.ply");
  const std::string header_end = "end_header\n";
  const std::size_t body = data.find(header_end) + header_end.size();
  EXPECT_NE(data.find("format binary_little_endian 1.0"), std::string::npos);
  ASSERT_EQ(data.size(), body + 6 * 24 + 4 * 13);
  double x4;
  std::memcpy(&x4, data.data() + body + 4 * 24 + 8, 8);  // y of vertex 4 (little-endian host)
  EXPECT_EQ(x4, 1.25);
  const auto tri = s.dt.triangles();
  const char* face = data.data() + body + 6 * 24;
  EXPECT_EQ(static_cast<unsigned char>(face[0]), 3);
  std::int32_t v[3];
  std::memcpy(v, face + 1, 12);
  EXPECT_EQ(v[0], static_cast<std::int32_t>(tri[0]));
  EXPECT_EQ(v[2], static_cast<std::int32_t>(tri[2]));
}

TEST(WriteMesh, SvgAndGeoJson) {
  const Sample s;
  TempDir dir;
  write_triangulation(dir / "p.svg", s.dt);
  const std::string svg = slurp(dir / "p.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1040\" height=\"1040\""), std::string::npos);
  EXPECT_NE(svg.find("id=\"edges\""), std::string::npos);
  std::size_t circles = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++circles;
  EXPECT_EQ(circles, 6u);
  // y points up: the point (0, 0) is drawn at the bottom left, (0, 2) at the top left.
  EXPECT_NE(svg.find("<circle cx=\"20.00\" cy=\"1020.00\""), std::string::npos);
  EXPECT_NE(svg.find("<circle cx=\"20.00\" cy=\"20.00\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");

  write_triangulation(dir / "t.geojson", s.dt);
  const std::string json = slurp(dir / "t.geojson");
  EXPECT_EQ(json.rfind("{\"type\":\"FeatureCollection\"", 0), 0u);
  EXPECT_NE(json.find("{\"triangle\":3}"), std::string::npos);
  EXPECT_EQ(json.find("{\"triangle\":4}"), std::string::npos);
}

// Two unit squares side by side, a duplicate of the first site, and a clipped-away site.
struct SampleCells {
  std::vector<double> xy = {0, 0, 1, 0, 1, 1, 0, 1, /**/ 1, 0, 2, 0, 2, 1, 1, 1, /**/ 0, 0, 1, 0, 1, 1, 0, 1};
  std::vector<std::uint32_t> offsets = {0, 4, 8, 12, 12};
  std::vector<std::uint32_t> representative = {0, 1, 0, 3};
  std::vector<double> sites = {0.5, 0.5, 1.5, 0.5, 0.5, 0.5, 9, 9};
  CellsView view() const {
    CellsView v;
    v.xy = xy;
    v.offsets = offsets;
    v.representative = representative;
    v.sites = sites;
    v.box = std::array<double, 4>{0, 0, 2, 1};
    return v;
  }
};

TEST(WriteCells, GeoJsonOnePolygonPerInputPoint) {
  const SampleCells c;
  TempDir dir;
  write_cells(dir / "c.geojson", c.view());
  const std::string json = slurp(dir / "c.geojson");
  EXPECT_NE(json.find("{\"site\":2},\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[0,0],[1,0],[1,1],[0,1],[0,0]]]}"),
            std::string::npos);
  EXPECT_NE(json.find("{\"site\":3},\"geometry\":null"), std::string::npos);
}

TEST(WriteCells, MeshesHoldDistinctCells) {
  const SampleCells c;
  TempDir dir;
  write_cells(dir / "c.off", c.view());
  const auto off = records(slurp(dir / "c.off"));
  EXPECT_EQ(off[1], (std::vector<std::string>{"12", "2", "0"}));
  EXPECT_EQ(off[14], (std::vector<std::string>{"4", "0", "1", "2", "3"}));
  EXPECT_EQ(off[15], (std::vector<std::string>{"4", "4", "5", "6", "7"}));
  write_cells(dir / "c.vtu", c.view());
  EXPECT_NE(slurp(dir / "c.vtu").find("<CellData Scalars=\"site\">"), std::string::npos);
  write_cells(dir / "c.svg", c.view());
  const std::string svg = slurp(dir / "c.svg");
  std::size_t paths = 0;
  for (std::size_t at = svg.find("<path fill="); at != std::string::npos; at = svg.find("<path fill=", at + 1)) ++paths;
  EXPECT_EQ(paths, 2u);
  EXPECT_NE(svg.find("id=\"clip\""), std::string::npos);
  EXPECT_THROW(write_cells(dir / "c.ele", c.view()), OutputError);
}

TEST(WriteGraph, FormatsAndErrors) {
  TempDir dir;
  const std::vector<double> xy = {0, 0, 1, 0, 0, 1};
  const std::vector<std::uint32_t> edges = {0, 1, 0, 2};
  write_graph(dir / "g.txt", xy, edges, "two edges");
  EXPECT_EQ(slurp(dir / "g.txt"), "# two edges: 2 edges, a b per line\n0 1\n0 2\n");
  WriteOptions one_based;
  one_based.first_index = 1;
  write_graph(dir / "g.edge", xy, edges, "two edges", one_based);
  EXPECT_EQ(slurp(dir / "g.edge").substr(0, 20), "2 0\n1 1 2\n2 1 3\n# tw");
  write_graph(dir / "g.vtu", xy, edges, "two edges");
  EXPECT_NE(slurp(dir / "g.vtu").find("NumberOfCells=\"2\""), std::string::npos);
  // An endpoint beyond the points and a format without lines are errors, and no file is left.
  EXPECT_THROW(write_graph(dir / "bad.txt", xy, std::vector<std::uint32_t>{0, 3}, "bad"), OutputError);
  EXPECT_THROW(write_graph(dir / "bad.ply", xy, edges, "bad"), OutputError);
  const Delaunay2 dt(xy);
  EXPECT_THROW(write_triangulation(dir / "bad.txt", dt), OutputError);
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"g.edge", "g.txt", "g.vtu"}));
}

TEST(WriteRaster, AsciiGridAndPng) {
  TempDir dir;
  const std::vector<double> values = {1, 2, NAN, 4, 5, 6};
  RasterView raster;
  raster.ncols = 3;
  raster.nrows = 2;
  raster.x = 10;
  raster.y = 20;
  raster.cell = 0.5;
  raster.values = values;
  write_raster(dir / "r.asc", raster);
  EXPECT_EQ(slurp(dir / "r.asc"),
            "ncols 3\nnrows 2\nxllcorner 10\nyllcorner 20\ncellsize 0.5\nNODATA_value -9999\n1 2 -9999\n4 5 6\n");
  write_raster(dir / "r.png", raster);
  EXPECT_EQ(slurp(dir / "r.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  RasterView wrong = raster;
  wrong.ncols = 4;
  EXPECT_THROW(write_raster(dir / "bad.asc", wrong), OutputError);
  EXPECT_THROW(write_raster(dir / "bad.svg", raster), OutputError);
  EXPECT_EQ(dir.files(), (std::vector<std::string>{"r.asc", "r.png"}));
}

TEST(WriteFormats, ByExtensionOrName) {
  EXPECT_EQ(output_format_for("a.OFF"), OutputFormat::off);
  EXPECT_EQ(output_format_for("a.json"), OutputFormat::geojson);
  EXPECT_EQ(output_format_for("a.ply"), OutputFormat::ply);
  EXPECT_FALSE(output_format_for("a.xyz"));
  EXPECT_FALSE(output_format_for("noext"));
  EXPECT_EQ(parse_output_format("ply-binary"), OutputFormat::ply_binary);
  for (OutputFormat f : {OutputFormat::node, OutputFormat::vtu, OutputFormat::geojson})
    EXPECT_EQ(parse_output_format(output_format_name(f)), f);
  const Sample s;
  TempDir dir;
  EXPECT_THROW(write_triangulation(dir / "a.xyz", s.dt), OutputError);
  WriteOptions options;
  options.format = OutputFormat::off;
  write_triangulation(dir / "a.xyz", s.dt, options);
  EXPECT_EQ(slurp(dir / "a.xyz").rfind("OFF\n", 0), 0u);
}

// ------------------------------------------------------------------------------- atomicity

TEST(AtomicWrite, FailureLeavesTheOldFileAndNoTemporary) {
  TempDir dir;
  { std::ofstream(dir / "old.off") << "previous content\n"; }
  io_detail::PolygonMesh mesh;
  const std::vector<double> xy = {0, 0, 1, 0, 0, 1};
  mesh.xy = xy;
  mesh.offsets = {0, 3};
  mesh.indices = {0, 1, 2};
  // An SVG is no polygon mesh: the writer throws after it has opened its temporary file.
  EXPECT_THROW(io_detail::write_polygon_mesh(dir / "old.off", OutputFormat::svg, mesh), OutputError);
  EXPECT_EQ(slurp(dir / "old.off"), "previous content\n");
  EXPECT_EQ(dir.files(), std::vector<std::string>{"old.off"});
  {
    io_detail::AtomicFile file(dir / "new.txt");
    file.text("never committed");
    EXPECT_EQ(dir.files().size(), 2u);  // the temporary exists while writing
  }
  EXPECT_EQ(dir.files(), std::vector<std::string>{"old.off"});
  io_detail::write_polygon_mesh(dir / "old.off", OutputFormat::off, mesh);
  EXPECT_EQ(slurp(dir / "old.off").rfind("OFF\n3 1 0\n", 0), 0u);
}

TEST(AtomicWrite, MissingDirectoryAndPermissions) {
  const Sample s;
  try {
    write_triangulation("/nonexistent/dir/t.off", s.dt);
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/t.off"), std::string::npos);
  }
  TempDir dir;
  const mode_t old_mask = ::umask(022);
  write_triangulation(dir / "t.off", s.dt);
  ::umask(old_mask);
  struct stat info {};
  ASSERT_EQ(::stat((dir / "t.off").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);  // as for any new file, not mkstemp's 0600
  fs::create_directories(dir / "isdir.off");
  EXPECT_THROW(write_triangulation(dir / "isdir.off", s.dt), OutputError);
}

// ------------------------------------------------------------------------ format registry

// Every writer accepts exactly the formats the registry says hold its content, and a refused
// format leaves no file behind.
TEST(FormatRegistry, WritersAgreeWithIt) {
  auto in = [](OutputFormat f) {
    WriteOptions options;
    options.format = f;
    return options;
  };
  const Sample s;
  const SampleCells c;
  const std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  const Delaunay3 dt3(xyz);
  const Voronoi3 cells3(dt3, ClipRegion3::box(-1, -1, -1, 2, 2, 2));
  const std::vector<std::uint32_t> edges = {0, 1, 1, 2};
  const std::vector<double> grid = {1, 2, 3, 4};
  const RasterView raster{.ncols = 2, .nrows = 2, .values = grid};
  const std::vector<std::uint32_t> segments = {0, 1, 1, 2};
  const Cdt2 cdt(s.xy, segments);
  const std::vector<std::pair<Content, std::function<void(const std::string&, OutputFormat)>>> writers = {
      {Content::triangulation, [&](const std::string& p, OutputFormat f) { write_triangulation(p, s.dt, in(f)); }},
      {Content::tetrahedralization, [&](const std::string& p, OutputFormat f) { write_tetrahedralization(p, dt3, in(f)); }},
      {Content::cells, [&](const std::string& p, OutputFormat f) { write_cells(p, c.view(), in(f)); }},
      {Content::cells3, [&](const std::string& p, OutputFormat f) { write_cells3(p, cells3, xyz, "%i %v", in(f)); }},
      {Content::graph, [&](const std::string& p, OutputFormat f) { write_graph(p, s.xy, edges, "g", in(f)); }},
      {Content::raster, [&](const std::string& p, OutputFormat f) { write_raster(p, raster, in(f)); }},
      {Content::constrained_triangulation, [&](const std::string& p, OutputFormat f) { write_cdt(p, cdt, CdtWriteOptions{.format = f, .first_index = 0, .markers = true, .attributes = false, .point_markers = {}, .title = {}}); }},
  };
  for (const auto& [content, write] : writers)
    for (const OutputFormat f : output_formats()) {
      SCOPED_TRACE(std::string(content_name(content)) + " as " + std::string(output_format_name(f)));
      TempDir dir;
      const std::string path = dir / "out";
      if (holds(f, content)) {
        EXPECT_NO_THROW(write(path, f));
        EXPECT_TRUE(fs::file_size(path) > 0);
      } else {
        try {
          write(path, f);
          ADD_FAILURE() << "written";
        } catch (const OutputError& e) {
          EXPECT_NE(std::string(e.what()).find("does not hold " + std::string(content_name(content))), std::string::npos)
              << e.what();
        }
        EXPECT_TRUE(dir.files().empty());
      }
    }
}

TEST(FormatRegistry, MessagesNameTheFormatsThatDo) {
  try {
    output_format("t.svg", OutputFormat::automatic, Content::tetrahedralization);
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_STREQ(e.what(), "t.svg: .svg does not hold tetrahedralizations (write one of .node .ele .neigh .face .mesh "
                           ".off .ply .obj .vtu)");
  }
  try {
    output_format("t.xyz", OutputFormat::automatic, Content::raster);
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_STREQ(e.what(), "t.xyz: no output format for this extension (rasters: write one of .asc .png)");
  }
  EXPECT_EQ(output_format("t.xyz", OutputFormat::png, Content::raster), OutputFormat::png);
  EXPECT_EQ(formats_holding(Content::values), std::vector<OutputFormat>{OutputFormat::txt});
}

// docs/formats.md carries the registry's table as it is.
TEST(FormatRegistry, DocumentedTableIsTheRegistry) {
  const Content contents[] = {Content::triangulation, Content::tetrahedralization, Content::cells, Content::cells3,
                              Content::graph, Content::raster, Content::values, Content::constrained_triangulation,
                              Content::surface, Content::values_list};
  std::string table = "| format |";
  for (const Content c : contents) table.append(" ").append(content_name(c)).append(" |");
  table += "\n|---|";
  for (std::size_t k = 0; k < std::size(contents); ++k) table += "---|";
  table += "\n";
  for (const OutputFormat f : output_formats()) {
    table.append("| ").append(output_format_name(f)).append(" |");
    for (const Content c : contents) table += holds(f, c) ? " ✓ |" : " |";
    table += "\n";
  }
  std::ifstream in(std::string(TESSERA_SOURCE_DIR) + "/docs/formats.md");
  std::stringstream docs;
  docs << in.rdbuf();
  EXPECT_NE(docs.str().find(table), std::string::npos) << "docs/formats.md should hold:\n" << table;
}

}  // namespace
}  // namespace tessera::test
