#include "source.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <system_error>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace tessera::io_detail {

Source::Location Source::locate(std::size_t offset) const {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t line_start = before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1;
  // UTF-8 continuation bytes (10xxxxxx) do not start a character.
  std::size_t column = 1;
  for (std::size_t i = line_start; i < offset; ++i)
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
  return {line, column};
}

void Source::fail(std::size_t offset, const std::string& what) const {
  const Location at = locate(offset);
  throw InputError(what, name, at.line, at.column);
}

FileText::FileText(const std::string& path) {
  auto fail = [&](const char* doing, int error) {
    throw InputError(std::string(doing) + ": " + std::strerror(error), path, 1, 1);
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("cannot open", errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) fail("cannot read", errno);
  if (S_ISDIR(info.st_mode)) fail("cannot read", EISDIR);
  if (S_ISREG(info.st_mode) && info.st_size > 0) {
    size_ = static_cast<std::size_t>(info.st_size);
    void* map = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (map != MAP_FAILED) {
      mapped_ = static_cast<const char*>(map);
      ::madvise(map, size_, MADV_SEQUENTIAL);
      return;
    }
  }
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0) {
      if (errno == EINTR) continue;
      fail("cannot read", errno);
    }
    if (got == 0) break;
    read_.append(buffer, static_cast<std::size_t>(got));
  }
}

FileText::~FileText() {
  if (mapped_) ::munmap(const_cast<char*>(mapped_), size_);
}

std::string_view strip_bom(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

NumberStatus parse_number(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  // std::from_chars takes no '+', which other writers emit ("+1.5e+03").
  if (first != last && *first == '+' && last - first > 1 && (first[1] == '.' || (first[1] >= '0' && first[1] <= '9')))
    ++first;
  if (first == last) return NumberStatus::not_a_number;
  const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range && end == last) {
    // Only this rare path needs to know which way it left the range.
    const std::string copy(first, last);
    const double rough = std::strtod(copy.c_str(), nullptr);
    return std::fabs(rough) > 1.0 ? NumberStatus::too_large : NumberStatus::too_small;
  }
  if (ec != std::errc() || end != last) return NumberStatus::not_a_number;
  // from_chars accepts "nan", "inf" and "infinity" in any case.
  if (!std::isfinite(value)) return NumberStatus::not_finite;
  return NumberStatus::ok;
}

std::string number_problem(NumberStatus status, std::string_view token) {
  // Built by append: GCC 12 reports a false -Wrestrict on the chained operator+ form.
  std::string quoted = "'";
  quoted.append(token.substr(0, 40)).append(token.size() > 40 ? "...'" : "'");
  switch (status) {
    case NumberStatus::ok: return {};
    case NumberStatus::not_a_number: return "not a number: " + quoted;
    case NumberStatus::not_finite: return "not a finite number: " + quoted;
    case NumberStatus::too_large: return "number too large for a double: " + quoted;
    case NumberStatus::too_small:
      return "number too small for a double (it would round to 0; write 0): " + quoted;
  }
  return {};
}

namespace {
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
}  // namespace

bool next_record(const Source& source, std::size_t& pos, std::vector<Field>& fields) {
  const std::string_view text = source.text;
  const char* base = text.data();
  while (pos < text.size()) {
    const void* newline = std::memchr(base + pos, '\n', text.size() - pos);
    const std::size_t eol = newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - base) : text.size();
    const void* hash = std::memchr(base + pos, '#', eol - pos);
    const std::size_t end = hash ? static_cast<std::size_t>(static_cast<const char*>(hash) - base) : eol;
    std::size_t i = pos;
    pos = eol + 1;

    fields.clear();
    std::optional<std::size_t> open_comma;  // a comma not yet followed by a field
    for (;;) {
      while (i < end && is_blank(base[i])) ++i;
      if (i == end) break;
      if (base[i] == ',') {
        if (fields.empty() || open_comma) source.fail(i, "empty field before ','");
        open_comma = i++;
        continue;
      }
      const std::size_t start = i;
      while (i < end && !is_blank(base[i]) && base[i] != ',') ++i;
      fields.push_back({start, i - start});
      open_comma.reset();
    }
    if (open_comma) source.fail(*open_comma, "empty field after ','");
    if (!fields.empty()) return true;
  }
  return false;
}

bool parse_count(std::string_view field, std::uint64_t& value) {
  const char* last = field.data() + field.size();
  const auto [end, ec] = std::from_chars(field.data(), last, value);
  return ec == std::errc() && end == last;
}

int checked_point_width(const Source& source, std::size_t offset, int count, int forced_dimension,
                        int& consistent, Values& values, const char* what_is_a_point) {
  if (consistent == 0) {
    if (forced_dimension == 0) {
      if (count != 2 && count != 3)
        source.fail(offset, std::string("expected 2 or 3 coordinates per ") + what_is_a_point +
                                ", found " + std::to_string(count) +
                                (count > 3 ? " (a dimension option keeps the first 2 or 3)" : ""));
      values.dimension = count;
    } else {
      if (count < forced_dimension)
        source.fail(offset, "expected at least " + std::to_string(forced_dimension) +
                                " coordinates per " + what_is_a_point + ", found " + std::to_string(count));
      values.dimension = forced_dimension;
    }
    consistent = count;
  } else if (count != consistent) {
    source.fail(offset, "expected " + std::to_string(consistent) + " values per " + what_is_a_point +
                            " (as in the first one), found " + std::to_string(count));
  }
  return values.dimension;
}

}  // namespace tessera::io_detail

namespace tessera::io_detail {

void Values::add_weight(const Source& source, const Field& field) {
  const std::string_view token = source.text.substr(field.start, field.size);
  double value = 0;
  const NumberStatus status = parse_number(token, value);
  if (status != NumberStatus::ok) source.fail(field.start, number_problem(status, token));
  if (weight_column == WeightColumn::radius) {
    if (value < 0) source.fail(field.start, "the radius " + std::string(token) + " is negative");
    if (!std::isfinite(value * value))
      source.fail(field.start, "the radius " + std::string(token) + " is too large: its square overflows");
    value *= value;
  }
  weights.push_back(value);
  if (weight_offsets) weight_offsets->push_back(field.start);
}

}  // namespace tessera::io_detail
