// tessera check INPUT [--triangles FILE.ele]: is this a valid Delaunay triangulation?
//
// Without --triangles it builds Tessera's triangulation and runs the library's exact
// validator. With --triangles it checks somebody else's triangles (Triangle's, say) exactly:
// the points' Delaunay triangulation is unique only up to cocircular ties, so a valid answer
// need not equal ours triangle for triangle, and the check is of the properties instead.
// (Candidate for the library next to validate() once its owners want it there.)
#include <algorithm>
#include <cstdio>
#include <memory>
#include <unordered_map>

#include "common.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/predicates.hpp"

namespace tessera::cli {
namespace {

struct CheckOptions {
  InputOptions input;
  std::string triangles;
  bool tin = false;
};

// The properties that make counter-clockwise triangles over the points their Delaunay
// triangulation: each triangle strictly counter-clockwise; no directed edge twice (no
// overlap along an edge); the boundary edges are exactly the convex hull's (with its
// collinear points), so the triangles, all positively oriented, cover the hull exactly once
// (the degree of the map is the boundary's winding number, 1); every distinct point a
// vertex; and no edge with its opposite vertex strictly inside the other triangle's
// circumcircle (local Delaunay everywhere implies global, Delaunay's lemma). Indices of
// merged duplicates stand for the point they were merged onto.
std::vector<std::string> check_given(const Delaunay2& dt, std::span<const std::uint32_t> given) {
  std::vector<std::string> problems;
  auto problem = [&](std::string what) {
    if (problems.size() < 50) problems.push_back(std::move(what));
  };
  const auto vertex_of = dt.vertex_of_input();
  const auto xy = dt.points();
  const auto P = [&](std::uint32_t v) { return xy.data() + 2 * std::size_t{v}; };
  const std::size_t count = given.size() / 3;
  std::vector<std::uint32_t> tri(given.size());
  for (std::size_t k = 0; k < given.size(); ++k) tri[k] = vertex_of[given[k]];

  auto key = [](std::uint32_t a, std::uint32_t b) { return std::uint64_t{a} << 32 | b; };
  std::vector<std::uint8_t> used(dt.input_size(), 0);
  std::vector<std::uint8_t> good(count, 1);
  for (std::size_t t = 0; t < count; ++t) {
    const std::uint32_t* c = &tri[3 * t];
    const std::string name = "triangle " + std::to_string(t);
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) {
      problem(name + " repeats a point");
      good[t] = 0;
      continue;
    }
    const int turn = orient2d(P(c[0]), P(c[1]), P(c[2]));
    if (turn <= 0) problem(name + (turn < 0 ? " is clockwise" : " is flat (its corners are collinear)"));
    for (std::uint32_t i = 0; i < 3; ++i) used[c[i]] = 1;
  }

  // The directed edges (a -> b, triangle side 3t + i) grouped by a and sorted by b: a
  // repeated edge is a neighbour in its group, and the twin b -> a a binary search away.
  struct Side {
    std::uint32_t to, at;
    bool operator<(const Side& o) const { return to < o.to || (to == o.to && at < o.at); }
  };
  const std::size_t n = dt.input_size();
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t t = 0; t < count; ++t)
    if (good[t])
      for (std::size_t i = 0; i < 3; ++i) ++start[tri[3 * t + (i + 1) % 3] + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<Side> sides(start[n]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < count; ++t)
      if (good[t])
        for (std::size_t i = 0; i < 3; ++i)
          sides[fill[tri[3 * t + (i + 1) % 3]]++] = {tri[3 * t + (i + 2) % 3], static_cast<std::uint32_t>(3 * t + i)};
  }
  for (std::size_t v = 0; v < n; ++v) std::sort(sides.begin() + start[v], sides.begin() + start[v + 1]);
  auto find_side = [&](std::uint32_t a, std::uint32_t b) -> const Side* {
    const auto first = sides.begin() + start[a], last = sides.begin() + start[a + 1];
    const auto it = std::lower_bound(first, last, Side{b, 0});
    return it != last && it->to == b ? &*it : nullptr;
  };

  // The hull, counter-clockwise, collinear points included: its edges in that direction.
  std::unordered_map<std::uint64_t, bool> hull_edge;  // -> seen as a boundary edge
  const auto hull = dt.hull();
  if (dt.dimension() == 2)
    for (std::size_t k = 0; k < hull.size(); ++k) hull_edge.emplace(key(hull[k], hull[(k + 1) % hull.size()]), false);

  for (std::uint32_t a = 0; a < n; ++a) {
    for (std::size_t s = start[a]; s < start[a + 1]; ++s) {
      const std::uint32_t b = sides[s].to, at = sides[s].at;
      if (s > start[a] && sides[s - 1].to == b) {
        problem("triangle " + std::to_string(at / 3) + " and triangle " + std::to_string(sides[s - 1].at / 3) +
                " overlap along the edge " + std::to_string(a) + "-" + std::to_string(b));
        continue;
      }
      const Side* twin = find_side(b, a);
      if (!twin) {
        const auto h = hull_edge.find(key(a, b));
        if (h == hull_edge.end())
          problem("the boundary edge " + std::to_string(a) + "-" + std::to_string(b) + " (triangle " +
                  std::to_string(at / 3) + ") is not on the convex hull: the triangles leave a hole or a gap");
        else
          h->second = true;
        continue;
      }
      if (a > b) continue;  // each interior edge once
      const std::uint32_t c = tri[at], d = tri[twin->at];
      // d strictly inside the circle of (a, b, c), counter-clockwise, breaks the empty circle;
      // on it (cocircular points) is a tie that either diagonal may take.
      if (incircle(P(a), P(b), P(c), P(d)) > 0)
        problem("edge " + std::to_string(a) + "-" + std::to_string(b) + " is not Delaunay: point " +
                std::to_string(d) + " is inside the circumcircle of triangle " + std::to_string(at / 3));
    }
  }
  for (const auto& [edge, seen] : hull_edge)
    if (!seen)
      problem("the hull edge " + std::to_string(edge >> 32) + "-" + std::to_string(edge & 0xFFFFFFFFu) +
              " is not the edge of any triangle");
  for (std::size_t i = 0; i < dt.input_size(); ++i)
    if (vertex_of[i] == i && !used[i] && dt.dimension() == 2)
      problem("point " + std::to_string(i) + " is not a vertex of any triangle");
  if (dt.dimension() < 2 && count > 0) problem("the points are collinear: no triangle can be valid");
  return problems;
}

int run_check(const CheckOptions& o) {
  Progress progress("tessera check");
  progress.stage("reading " + o.input.path);
  const PointSet points = read_input(o.input);
  if (points.dimension == 3 && !o.tin) {
    if (!o.triangles.empty()) throw UsageError("--triangles checks 2D triangles (x y input, or --tin)");
    progress.stage("tetrahedralizing " + std::to_string(points.size()) + " points");
    const Delaunay3 dt3(points.coordinates);
    progress.stage("validating");
    const std::vector<std::string> problems = validate(dt3).problems;
    const std::string what = std::to_string(points.size()) + " points (" + std::to_string(dt3.vertex_count()) +
                             " distinct), " + std::to_string(dt3.tetrahedron_count()) + " tetrahedra";
    if (problems.empty()) {
      std::printf("OK: %s: a valid Delaunay tetrahedralization\n", what.c_str());
      return exit_ok;
    }
    std::printf("INVALID: %s: %zu problem%s\n", what.c_str(), problems.size(), problems.size() == 1 ? "" : "s");
    for (const std::string& p : problems) std::printf("  %s\n", p.c_str());
    return exit_invalid;
  }
  progress.stage("triangulating " + std::to_string(points.size()) + " points");
  const Delaunay2 dt(points.xy());

  std::vector<std::string> problems;
  std::string what;
  if (o.triangles.empty()) {
    progress.stage("validating");
    problems = validate(dt).problems;
    what = std::to_string(dt.triangle_count()) + " triangles";
  } else {
    progress.stage("reading " + o.triangles);
    const TriangleSet given = read_ele(o.triangles, points.size());
    progress.stage("checking " + o.triangles);
    problems = check_given(dt, given.triangles);
    what = std::to_string(given.triangles.size() / 3) + " triangles of " + o.triangles;
  }
  progress.stage("done");
  const std::string points_text = std::to_string(points.size()) + " points (" + std::to_string(dt.vertex_count()) +
                                  " distinct)";
  if (problems.empty()) {
    std::printf("OK: %s, %s: a valid Delaunay triangulation\n", points_text.c_str(), what.c_str());
    return exit_ok;
  }
  std::printf("INVALID: %s, %s: %zu problem%s%s\n", points_text.c_str(), what.c_str(), problems.size(),
              problems.size() == 1 ? "" : "s", problems.size() >= 20 ? " (the first ones)" : "");
  for (const std::string& p : problems) std::printf("  %s\n", p.c_str());
  return exit_invalid;
}

}  // namespace

Command add_check(CLI::App& parent) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* app = parent.add_subcommand("check", "Check exactly that a Delaunay triangulation of INPUT is valid");
  add_input_options(*app, options->input);
  app->add_option("--triangles", options->triangles,
                  "Check the triangles of this Triangle .ele file (node numbers from the file's first "
                  "triangle number) instead of Tessera's own triangulation");
  app->add_flag("--tin", options->tin, "x y z input: check the triangulation by x and y instead of the tetrahedralization");
  app->footer(std::string("Prints OK, or INVALID and the problems found (orientation, overlaps, holes, "
                          "unused points, empty circles; for x y z input empty spheres).\n\n") +
              kExitCodeHelp);
  return {app, [options] { return run_check(*options); }};
}

}  // namespace tessera::cli
