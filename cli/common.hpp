// What the subcommands share: exit codes, the input and output options, statistics, timing
// and the progress line. The commands themselves are thin: they parse options, call the
// library, and turn its exceptions into one line on stderr and an exit code (in main.cpp).
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "tessera/io.hpp"  // (declares the triangulation classes)

namespace tessera::cli {

enum ExitCode : int {
  exit_ok = 0,
  exit_invalid = 1,  // check: the triangulation is not valid
  exit_usage = 2,
  exit_input = 3,
  exit_output = 4,
  exit_failure = 5,  // anything else: out of memory, an algorithm not available
};

// The exit codes as every --help shows them.
extern const char* const kExitCodeHelp;

// A bad option value found after parsing (exit 2).
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// A subcommand: its CLI11 app, and what to run once it is parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};
Command add_delaunay(CLI::App& parent);
Command add_voronoi(CLI::App& parent);
Command add_check(CLI::App& parent);
Command add_graph(CLI::App& parent);
Command add_interpolate(CLI::App& parent);
Command add_quality(CLI::App& parent);
Command add_empty(CLI::App& parent);
Command add_cdt(CLI::App& parent);
Command add_mesh(CLI::App& parent);
Command add_triangle(CLI::App& parent);
Command add_alpha(CLI::App& parent);
Command add_reconstruct(CLI::App& parent);

// Names as CLI11's IsMember takes them (from the library's *_names()).
std::vector<std::string> strings(const std::vector<std::string_view>& names);

// --threads for the commands that build a triangulation (0, the default: one per core).
void add_threads_option(CLI::App& app, unsigned& threads, const std::string& what = "the triangulation");

struct InputOptions {
  std::string path;
  std::string format = "auto";
  int dimension = 0;
  bool weights = false, radii = false;  // weighted points: a weight (or radius) column
  WeightColumn weight_column() const noexcept {
    return radii ? WeightColumn::radius : weights ? WeightColumn::weight : WeightColumn::none;
  }
};
void add_input_options(CLI::App& app, InputOptions& input);
// --weights and --radii, for the commands that take weighted points.
void add_weight_options(CLI::App& app, InputOptions& input);
PointSet read_input(const InputOptions& input);

struct OutputOptions {
  std::vector<std::string> paths;
  std::string format = "auto";
};
void add_output_options(CLI::App& app, OutputOptions& output, const std::string& what);
// The format of each output path (--format, else its extension), each one holding one of
// `any_of`: checked before any work is done (UsageError, with `hint` appended).
std::vector<OutputFormat> output_formats(const OutputOptions& output, std::initializer_list<Content> any_of,
                                         const std::string& hint = "");

// Statistics printed by --stats: keys in insertion order, values already JSON-encoded.
class Stats {
public:
  Stats& add(const std::string& key, long long value);
  Stats& add(const std::string& key, std::size_t value) { return add(key, static_cast<long long>(value)); }
  Stats& add(const std::string& key, int value) { return add(key, static_cast<long long>(value)); }
  Stats& add(const std::string& key, double value);
  // A duration in milliseconds, to the microsecond (finer is noise).
  Stats& add_ms(const std::string& key, double ms);
  Stats& add(const std::string& key, const std::string& value);
  Stats& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  Stats& add(const std::string& key, const std::vector<std::string>& values);
  Stats& add(const std::string& key, const std::vector<double>& values);
  // "json": one JSON object; "text": one "key: value" per line.
  std::string format(const std::string& style) const;
  // Prints to stdout in the --stats style; without one, as text when nothing was written
  // (then the statistics are the result).
  void print(const std::string& style, const std::vector<std::string>& outputs) const;

private:
  std::vector<std::pair<std::string, std::string>> entries_;
};
void add_stats_option(CLI::App& app, std::string& stats);

// The hidden points of a regular triangulation; none in a Delaunay one.
std::size_t hidden_count(const Delaunay2& dt);
std::size_t hidden_count(const Delaunay3& dt);
std::size_t hidden_count(const Regular2& rt);
std::size_t hidden_count(const Regular3& rt);
// "vertices", "duplicates" (inputs merged onto another) and "hidden" of a triangulation of
// `inputs` points, Delaunay or regular.
template <class Triangulation>
Stats& add_vertex_counts(Stats& stats, const Triangulation& t, std::size_t inputs) {
  const std::size_t hidden = hidden_count(t);
  return stats.add("vertices", t.vertex_count())
      .add("duplicates", inputs - t.vertex_count() - hidden)
      .add("hidden", hidden);
}

// Milliseconds since construction.
class Stopwatch {
public:
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// "tessera delaunay: building... 2.4 s" on stderr, redrawn in place, for runs longer than a
// second and only when stderr is a terminal (never in logs and pipes). Cleared on destruction.
class Progress {
public:
  explicit Progress(std::string command);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void stage(const std::string& what);

private:
  void loop();
  std::string command_;
  std::string stage_;
  bool enabled_ = false;
  bool stop_ = false;
  bool drawn_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace tessera::cli
