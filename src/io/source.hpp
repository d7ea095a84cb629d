// What every reader shares: the whole file in memory, positions as byte offsets that become
// line and column only when an error is reported, and the one number parser.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/error.hpp"
#include "tessera/io.hpp"

namespace tessera::io_detail {

// The text of one input and its name for messages. Offsets are into `text`, which starts
// after a UTF-8 byte order mark if the file had one.
struct Source {
  std::string_view text;
  std::string name;

  struct Location {
    std::size_t line, column;
  };
  // 1-based line and column (in characters, UTF-8 aware) of a byte offset.
  Location locate(std::size_t offset) const;
  [[noreturn]] void fail(std::size_t offset, const std::string& what) const;
};

// A whole file in memory: mapped when it is a regular file (no copy, and no zero-filled
// buffer, which cost more than the parsing of 10^6 points), read otherwise (pipes).
class FileText {
public:
  // InputError at 1:1 if the file cannot be opened or read.
  explicit FileText(const std::string& path);
  ~FileText();
  FileText(const FileText&) = delete;
  FileText& operator=(const FileText&) = delete;
  std::string_view text() const noexcept { return mapped_ ? std::string_view(mapped_, size_) : std::string_view(read_); }

private:
  const char* mapped_ = nullptr;
  std::size_t size_ = 0;
  std::string read_;
};
// Drops a UTF-8 byte order mark.
std::string_view strip_bom(std::string_view text);

enum class NumberStatus { ok, not_a_number, not_finite, too_large, too_small };
// Parses one whole token as a double (a leading '+' is allowed).
NumberStatus parse_number(std::string_view token, double& value);
// The error message for a token that did not parse; empty for NumberStatus::ok.
std::string number_problem(NumberStatus status, std::string_view token);

// One field of a line: its offset and size.
struct Field {
  std::size_t start, size;
};

// The parsed values of one reader, and optionally the offset of each, which is only
// recorded in a second pass, to place a range problem found after parsing.
// A polygon ring read by the WKT or GeoJSON parser: points first .. end-1 of the values.
struct Ring {
  std::size_t first, end;
  std::size_t offset;          // where the ring starts in the text
  std::size_t polygon, ring;   // 0-based: the polygon in the file, the ring in its polygon
};

struct Values {
  std::vector<double> coordinates;
  int dimension = 0;  // 2 or 3 once known
  std::uint32_t first_index = 0;
  std::vector<std::size_t>* offsets = nullptr;
  // Weighted points: what the weight column holds, the weights and (second pass) where each is.
  WeightColumn weight_column = WeightColumn::none;
  std::vector<double> weights;
  std::vector<std::size_t>* weight_offsets = nullptr;
  // Set: polygons are read too (POLYGON/MULTIPOLYGON, Polygon/MultiPolygon), their rings listed here.
  std::vector<Ring>* rings = nullptr;

  void add(double value, std::size_t offset) {
    coordinates.push_back(value);
    if (offsets) offsets->push_back(offset);
  }
  bool weighted() const noexcept { return weight_column != WeightColumn::none; }
  // The weight field at `field` (a weight, or a radius that must be >= 0 and is squared).
  void add_weight(const Source& source, const Field& field);
};

// How many values of a point with `count` values to keep: checks the count against the
// dimension (fixing it from the first point when it is not forced) and fails at `offset`.
// `consistent` is the count of the first point, which all points must share (0 before it).
int checked_point_width(const Source& source, std::size_t offset, int count, int forced_dimension,
                        int& consistent, Values& values, const char* what_is_a_point);


// Reads the line that starts at `pos` and later ones up to the first with a field, splits it
// into fields (white space or commas; '#' starts a comment) and moves `pos` past it. False
// at the end of the text. Consecutive commas, or a comma at either end of a line, leave an
// empty field, which is an error: it is a missing value in CSV.
bool next_record(const Source& source, std::size_t& pos, std::vector<Field>& fields);
// A whole field as a non-negative integer.
bool parse_count(std::string_view field, std::uint64_t& value);

void parse_text(const Source& source, int forced_dimension, Values& values);
void parse_node(const Source& source, int forced_dimension, Values& values);
void parse_geojson(const Source& source, int forced_dimension, Values& values);
void parse_wkt(const Source& source, int forced_dimension, Values& values);
void parse_ply(const Source& source, int forced_dimension, Values& values);

}  // namespace tessera::io_detail
