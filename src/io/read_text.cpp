// Plain text points: .xy, .xyz, .txt, .csv. One point per line, fields separated by white
// space or commas, '#' comments, header lines before the first data line, and an optional
// count line (CGAL's .xyz files start with the number of points). Weighted points carry
// their weight (or radius) right after the coordinates.
#include <algorithm>
#include <optional>

#include "source.hpp"

namespace tessera::io_detail {
namespace {

bool all_digits(std::string_view s) {
  if (s.empty() || s.size() > 18) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

void parse_text(const Source& source, int forced_dimension, Values& values) {
  const std::string_view text = source.text;
  std::vector<Field> tokens;
  bool seen_data = false;
  int consistent = 0;
  std::size_t rows = 0;
  std::optional<std::pair<std::size_t, std::size_t>> count_line;  // announced count, its offset

  std::size_t pos = 0;
  while (next_record(source, pos, tokens)) {
    auto field = [&](std::size_t k) { return text.substr(tokens[k].start, tokens[k].size); };

    double value = 0;
    if (!seen_data) {
      // A header is a line before the data whose first field is no number at all; "nan"
      // and "inf" are numbers here, so that they are reported rather than skipped.
      if (parse_number(field(0), value) == NumberStatus::not_a_number) continue;
      seen_data = true;
      if (tokens.size() == 1 && all_digits(field(0))) {
        count_line = {std::stoull(std::string(field(0))), tokens[0].start};
        continue;
      }
    }

    // A line that is not numbers at all reads better as that than as a wrong field count.
    if (const NumberStatus first = parse_number(field(0), value); first != NumberStatus::ok)
      source.fail(tokens[0].start, number_problem(first, field(0)));
    // Weighted, the weight follows the coordinates: the point has one value less.
    const int count = static_cast<int>(tokens.size()) - (values.weighted() ? 1 : 0);
    const char* what = values.weighted() ? "line before its weight" : "line";
    if (count < 1) source.fail(tokens.back().start + tokens.back().size, "expected the coordinates and then the weight");
    if (consistent == 0 ? (forced_dimension == 0 ? (count != 2 && count != 3) : count < forced_dimension)
                        : count != consistent) {
      const int expected = consistent != 0 ? consistent : forced_dimension != 0 ? forced_dimension : count < 2 ? 2 : 3;
      const std::size_t at = count > expected ? tokens[static_cast<std::size_t>(expected)].start
                                              : tokens.back().start + tokens.back().size;
      checked_point_width(source, at, count, forced_dimension, consistent, values, what);
    }
    const int width = checked_point_width(source, tokens[0].start, count, forced_dimension, consistent, values, what);
    if (rows == 0) {
      // Room for as many lines as the first one's length suggests: growing by copies costs
      // a tenth of the parse of a large file.
      const std::size_t line_length = std::max<std::size_t>(tokens.back().start + tokens.back().size - tokens[0].start + 1, 4);
      values.coordinates.reserve((text.size() - tokens[0].start) / line_length * static_cast<std::size_t>(width) * 21 / 20 + 16);
    }
    for (int k = 0; k < width; ++k) {
      const std::size_t kk = static_cast<std::size_t>(k);
      const NumberStatus status = parse_number(field(kk), value);
      if (status != NumberStatus::ok) source.fail(tokens[kk].start, number_problem(status, field(kk)));
      values.add(value, tokens[kk].start);
    }
    if (values.weighted()) values.add_weight(source, tokens[static_cast<std::size_t>(width)]);
    ++rows;
  }

  if (count_line && count_line->first != rows)
    source.fail(count_line->second, "the count line announces " + std::to_string(count_line->first) +
                                        " points but the file has " + std::to_string(rows));
}

}  // namespace tessera::io_detail
