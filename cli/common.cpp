#include "common.hpp"

#include <charconv>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <unistd.h>

#include "tessera/regular2.hpp"
#include "tessera/regular3.hpp"

namespace tessera::cli {

const char* const kExitCodeHelp =
    "Exit status:\n"
    "  0  success\n"
    "  1  check only: the triangulation is not valid (the problems are printed)\n"
    "  2  usage error: unknown option, bad value, output extension with no format\n"
    "  3  input error, reported as FILE:LINE:COL: what is wrong\n"
    "  4  output error: a file could not be written (no partial file is left)\n"
    "  5  other failure (out of memory, an algorithm that is not available yet)";

std::vector<std::string> strings(const std::vector<std::string_view>& names) {
  return {names.begin(), names.end()};
}

void add_threads_option(CLI::App& app, unsigned& threads, const std::string& what) {
  app.add_option("--threads", threads, "Threads for " + what + " (default: one per core; the result is the same)")
      ->check(CLI::Range(1, 63));
}

void add_input_options(CLI::App& app, InputOptions& input) {
  app.add_option("INPUT", input.path, "Points: .xy .xyz .txt .csv (text), .node (Triangle), .geojson, .wkt, .ply")
      ->required();
  app.add_option("--input-format", input.format, "Read INPUT as this format instead of by its extension")
      ->check(CLI::IsMember({"auto", "text", "csv", "node", "geojson", "wkt", "ply"}));
  app.add_option("--dimension", input.dimension,
                 "Values per point: 2 or 3 (default: from the data); keeps the first 2 or 3 columns")
      ->check(CLI::IsMember({2, 3}));
}

void add_weight_options(CLI::App& app, InputOptions& input) {
  auto* weights = app.add_flag("--weights", input.weights,
                               "Weighted points: each text line ends with a weight (x y w, x y z w); a .node file's "
                               "first attribute is the weight (TetGen's -w). Negative weights are allowed");
  app.add_flag("--radii", input.radii, "Weighted points whose weight column is a radius r >= 0 (the weight is r^2)")
      ->excludes(weights);
}

PointSet read_input(const InputOptions& input) {
  ReadOptions options;
  options.format = parse_point_format(input.format).value_or(PointFormat::automatic);
  options.dimension = input.dimension;
  options.weights = input.weight_column();
  return read_points(input.path, options);
}

void add_output_options(CLI::App& app, OutputOptions& output, const std::string& what) {
  app.add_option("-o,--output", output.paths,
                 "Write " + what + " to this file, in the format of its extension; repeat for several")
      ->allow_extra_args(false);
  app.add_option("--format", output.format,
                 "Write every output in this format instead of by its extension")
      ->check(CLI::IsMember([] {
        std::vector<std::string> names = {"auto"};
        for (const OutputFormat f : tessera::output_formats()) names.emplace_back(output_format_name(f));
        return names;
      }()));
}

std::vector<OutputFormat> output_formats(const OutputOptions& output, std::initializer_list<Content> any_of,
                                         const std::string& hint) {
  const auto chosen = parse_output_format(output.format).value_or(OutputFormat::automatic);
  std::vector<OutputFormat> formats;
  for (const std::string& path : output.paths) {
    const auto format = chosen != OutputFormat::automatic ? std::optional(chosen) : output_format_for(path);
    if (format && std::any_of(any_of.begin(), any_of.end(), [&](Content c) { return holds(*format, c); })) {
      formats.push_back(*format);
      continue;
    }
    try {
      output_format(path, chosen, *any_of.begin());
    } catch (const tessera::OutputError& e) {
      throw UsageError(e.what() + hint);
    }
  }
  return formats;
}

namespace {
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(c));
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}
std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}
}  // namespace

Stats& Stats::add(const std::string& key, long long value) {
  entries_.emplace_back(key, std::to_string(value));
  return *this;
}
Stats& Stats::add(const std::string& key, double value) {
  entries_.emplace_back(key, json_number(value));
  return *this;
}
Stats& Stats::add_ms(const std::string& key, double ms) {
  entries_.emplace_back(key, json_number(std::round(ms * 1000) / 1000));
  return *this;
}
Stats& Stats::add(const std::string& key, const std::string& value) {
  entries_.emplace_back(key, json_string(value));
  return *this;
}
Stats& Stats::add(const std::string& key, const std::vector<std::string>& values) {
  std::string list = "[";
  for (std::size_t i = 0; i < values.size(); ++i) list += (i ? ", " : "") + json_string(values[i]);
  entries_.emplace_back(key, list + "]");
  return *this;
}
Stats& Stats::add(const std::string& key, const std::vector<double>& values) {
  std::string list = "[";
  for (std::size_t i = 0; i < values.size(); ++i) list += (i ? ", " : "") + json_number(values[i]);
  entries_.emplace_back(key, list + "]");
  return *this;
}

void Stats::print(const std::string& style, const std::vector<std::string>& outputs) const {
  const std::string chosen = !style.empty() ? style : outputs.empty() ? "text" : "";
  if (!chosen.empty()) std::fputs(format(chosen).c_str(), stdout);
}

std::string Stats::format(const std::string& style) const {
  std::string out;
  if (style == "json") {
    out = "{";
    for (std::size_t i = 0; i < entries_.size(); ++i)
      out += (i ? ", " : "") + json_string(entries_[i].first) + ": " + entries_[i].second;
    return out + "}\n";
  }
  for (const auto& [key, value] : entries_) out += key + ": " + value + "\n";
  return out;
}

void add_stats_option(CLI::App& app, std::string& stats) {
  app.add_option("--stats", stats,
                 "Print counts (input points, vertices, duplicates, triangles, hull size, dimension) and "
                 "times in ms on stdout: json or text")
      ->check(CLI::IsMember({"json", "text"}));
}

Progress::Progress(std::string command) : command_(std::move(command)) {
  enabled_ = ::isatty(STDERR_FILENO) == 1;
  if (enabled_) thread_ = std::thread([this] { loop(); });
}

Progress::~Progress() {
  if (!enabled_) return;
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Progress::stage(const std::string& what) {
  std::lock_guard lock(mutex_);
  stage_ = what;
}

void Progress::loop() {
  const Stopwatch clock;
  std::unique_lock lock(mutex_);
  // Quiet for the first second: most runs end before anything would be drawn.
  wake_.wait_for(lock, std::chrono::seconds(1), [this] { return stop_; });
  while (!stop_) {
    std::fprintf(stderr, "\r\033[K%s: %s... %.1f s", command_.c_str(), stage_.c_str(), clock.ms() / 1000);
    std::fflush(stderr);
    drawn_ = true;
    wake_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stop_; });
  }
  if (drawn_) {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
  }
}

std::size_t hidden_count(const Delaunay2&) { return 0; }
std::size_t hidden_count(const Delaunay3&) { return 0; }
std::size_t hidden_count(const Regular2& rt) { return rt.hidden_count(); }
std::size_t hidden_count(const Regular3& rt) { return rt.hidden_count(); }

}  // namespace tessera::cli
