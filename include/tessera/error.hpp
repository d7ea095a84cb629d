// Errors thrown by Tessera. The library never prints and never exits: every failure is
// one of these exceptions, and the front ends (CLI, Python) translate them.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace tessera {

// Base of every exception the library throws.
class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Input that Tessera cannot accept: malformed text, NaN or infinity, values outside the
// range where the predicates are exact, wrong counts. Carries where the problem is when
// the input came from a file (line and column are 1-based; 0 means "not known").
class InputError : public Error {
public:
  explicit InputError(const std::string& what, std::string file = {}, std::size_t line = 0,
                      std::size_t column = 0);

  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }
  std::size_t column() const noexcept { return column_; }
  // The message without the location prefix.
  const std::string& reason() const noexcept { return reason_; }

private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string reason_;
};

// The errors below carry what is wrong as data, so that a front end names the offending
// entry in its own terms (numpy's points[i, j], a file's line) without redoing the work.
// Each is an InputError whose message says the same in words.

// A value that puts data outside the kernel's range (range.hpp): not finite, or too far in
// magnitude from another value of the same data set.
struct RangeIssue {
  enum class Kind { not_finite, spread } kind;
  bool in_weights;    // the offending value is a weight, not a coordinate
  std::size_t index;  // its index in the span that was checked
  std::string message;
};

// Thrown by every entry point whose coordinates (or weights) leave the range. index() is the
// offending value's position in the call's own values: coordinate axis index() % dimension
// of point index() / dimension, or weight index() (in_weights()).
class RangeError : public InputError {
public:
  RangeError(RangeIssue issue, int dimension, const std::string& what)
      : InputError(what), issue_(std::move(issue)), dimension_(dimension) {}
  RangeIssue::Kind kind() const noexcept { return issue_.kind; }
  bool in_weights() const noexcept { return issue_.in_weights; }
  std::size_t index() const noexcept { return issue_.index; }
  int dimension() const noexcept { return dimension_; }
  // The point the value belongs to.
  std::size_t point() const noexcept {
    return issue_.in_weights || dimension_ <= 0 ? issue_.index : issue_.index / static_cast<std::size_t>(dimension_);
  }
  // What is wrong with the value, without where it is.
  const std::string& issue() const noexcept { return issue_.message; }

private:
  RangeIssue issue_;
  int dimension_;
};

// A constraint segment that names no point (an endpoint id out of range): segment().
class SegmentError : public InputError {
public:
  SegmentError(std::size_t segment, const std::string& what) : InputError(what), segment_(segment) {}
  std::size_t segment() const noexcept { return segment_; }

private:
  std::size_t segment_;
};

// Two constraint segments that cross, where crossings are not to be split (Cdt2Options).
class CrossingSegmentsError : public InputError {
public:
  CrossingSegmentsError(std::size_t first, std::size_t second, const std::string& what)
      : InputError(what), first_(first), second_(second) {}
  std::size_t first() const noexcept { return first_; }
  std::size_t second() const noexcept { return second_; }

private:
  std::size_t first_, second_;
};

// A hole or region seed (Domain2) that is not finite or lies outside the triangulation:
// which list, its index in it, and what is wrong ("hole 2 at (5, 5) lies outside ..." is
// "hole", 2 and " at (5, 5) lies outside ...", so a caller may number the seed its own way).
class SeedError : public InputError {
public:
  enum class Kind { hole, region };
  SeedError(Kind kind, std::size_t index, const std::string& detail)
      : InputError(std::string(kind == Kind::hole ? "hole " : "region ") + std::to_string(index) + detail),
        kind_(kind), index_(index), detail_(detail) {}
  Kind kind() const noexcept { return kind_; }
  std::size_t index() const noexcept { return index_; }
  const std::string& detail() const noexcept { return detail_; }

private:
  Kind kind_;
  std::size_t index_;
  std::string detail_;
};

}  // namespace tessera
