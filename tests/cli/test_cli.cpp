// End-to-end tests of the `tessera` command: the built binary run on files, as a user runs it.
// Good runs write every requested file; every bad input exits 3 with FILE:LINE:COL on one
// line of stderr and leaves no output (nor temporary) file behind.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tessera/cdt2.hpp"
#include "tessera/io.hpp"

namespace tessera::test {
namespace {

namespace fs = std::filesystem;

const std::string kTessera = TESSERA_CLI_PATH;
const std::string kStair = std::string(TESSERA_DATA_DIR) + "/stair-noise00.xy";

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class Cli : public ::testing::Test {
protected:
  void SetUp() override {
    static int counter = 0;
    dir_ = fs::temp_directory_path() / ("tessera-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(dir_ / "out");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(dir_ / name, std::ios::binary) << content;
    return path(name);
  }
  // Runs `tessera ARGS`; stdout and stderr are kept in out_ and err_.
  int run(const std::string& args) {
    const std::string command = kTessera + " " + args + " >" + path("stdout") + " 2>" + path("stderr") + " </dev/null";
    const int status = std::system(command.c_str());
    out_ = slurp(path("stdout"));
    err_ = slurp(path("stderr"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::vector<std::string> outputs() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_ / "out")) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  // One line on stderr that starts with `prefix`.
  void expect_one_error_line(const std::string& prefix) const {
    EXPECT_EQ(err_.rfind(prefix, 0), 0u) << err_;
    EXPECT_EQ(count_of(err_, "\n"), 1u) << err_;
  }

  fs::path dir_;
  std::string out_, err_;
};

TEST_F(Cli, HelpOnEverySubcommandListsTheExitCodes) {
  for (const char* sub : {"", "delaunay ", "voronoi ", "graph ", "interpolate ", "quality ", "check ", "empty "}) {
    EXPECT_EQ(run(std::string(sub) + "--help"), 0) << sub;
    EXPECT_NE(out_.find("Exit status"), std::string::npos) << sub;
    EXPECT_NE(out_.find("3  input error"), std::string::npos) << sub;
  }
  EXPECT_EQ(run("--version"), 0);
  EXPECT_EQ(out_.rfind("tessera ", 0), 0u);
}

TEST_F(Cli, UsageErrorsExit2) {
  EXPECT_EQ(run(""), 2);
  expect_one_error_line("tessera: usage error:");
  EXPECT_EQ(run("delaunay"), 2);  // INPUT missing
  expect_one_error_line("tessera delaunay: usage error:");
  EXPECT_EQ(run("delaunay " + kStair + " --no-such-option"), 2);
  EXPECT_EQ(run("delaunay " + kStair + " --algorithm fastest"), 2);
  EXPECT_EQ(run("delaunay " + kStair + " --stats yaml"), 2);
  EXPECT_EQ(run("delaunay " + kStair + " -o " + path("out/t.xyz")), 2);  // no format for .xyz
  expect_one_error_line("tessera delaunay: usage error: " + path("out/t.xyz"));
  EXPECT_EQ(run("voronoi " + kStair + " --box 1 0 0 1 -o " + path("out/v.svg")), 2);
  EXPECT_EQ(run("voronoi " + kStair + " --box 0 0 1 -o " + path("out/v.svg")), 2);
  EXPECT_EQ(run("voronoi " + kStair + " -o " + path("out/v.ele")), 2);  // cells are no triangulation
  EXPECT_TRUE(outputs().empty());
}

TEST_F(Cli, DelaunayWritesEveryOutput) {
  std::string args = "delaunay " + kStair + " --stats json";
  const std::vector<std::string> names = {"s.edge", "s.ele", "s.geojson", "s.neigh", "s.node", "s.obj",
                                          "s.off",  "s.ply", "s.svg",     "s.vtu"};
  for (const auto& name : names) args += " -o " + path("out/" + name);
  ASSERT_EQ(run(args), 0) << err_;
  EXPECT_EQ(err_, "");  // no progress line when stderr is no terminal
  EXPECT_EQ(outputs(), names);
  // 160 points, 15 on the hull: f = 2n - 2 - k = 303, e = 3n - 3 - k = 462.
  EXPECT_NE(out_.find("\"input_points\": 160"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"triangles\": 303"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"hull_size\": 15"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"duplicates\": 0"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"build_ms\": "), std::string::npos) << out_;
  EXPECT_EQ(slurp(path("out/s.ele")).rfind("303 3 0\n", 0), 0u);
  EXPECT_EQ(slurp(path("out/s.edge")).rfind("462 1\n", 0), 0u);
  EXPECT_EQ(slurp(path("out/s.off")).rfind("OFF\n160 303 0\n", 0), 0u);
  EXPECT_EQ(count_of(slurp(path("out/s.svg")), "<circle"), 160u);

  // Triangle's own numbering rule: a 1-based .node in gives 1-based files out.
  ASSERT_EQ(run("delaunay " + path("out/s.node") + " -o " + path("out/r.ele")), 0) << err_;
  EXPECT_EQ(slurp(path("out/r.ele")).substr(0, 10), "303 3 0\n0 ");
  std::string one_based = "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n";
  ASSERT_EQ(run("delaunay " + write("one.node", one_based) + " -o " + path("out/one.ele")), 0) << err_;
  EXPECT_EQ(slurp(path("out/one.ele")).rfind("1 3 0\n1 ", 0), 0u);
}

TEST_F(Cli, DelaunayWithoutOutputsPrintsStatistics) {
  ASSERT_EQ(run("delaunay " + kStair), 0);
  EXPECT_NE(out_.find("triangles: 303"), std::string::npos) << out_;
  ASSERT_EQ(run("delaunay " + kStair + " --seed 12345 --stats text"), 0);
  EXPECT_NE(out_.find("triangles: 303"), std::string::npos) << out_;
}

TEST_F(Cli, TinKeepsHeights) {
  const std::string xyz = write("h.xyz", "0 0 1\n1 0 2\n0 1 3\n1 1 4\n");
  ASSERT_EQ(run("delaunay " + xyz + " --tin -o " + path("out/h.off") + " --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"input_dimension\": 3"), std::string::npos);
  EXPECT_EQ(slurp(path("out/h.off")).rfind("OFF\n4 2 0\n0 0 1\n1 0 2\n0 1 3\n1 1 4\n", 0), 0u);
}

// x y z input is tetrahedralized: the unit cube's corners and center give 12 tetrahedra
// (each of the 6 faces split in 2, coned to the center) and 12 hull triangles.
TEST_F(Cli, ThreeDimensionalInputIsTetrahedralized) {
  std::string cube;
  for (int i = 0; i < 8; ++i) cube += std::to_string(i & 1) + " " + std::to_string(i >> 1 & 1) + " " + std::to_string(i >> 2) + "\n";
  const std::string xyz = write("cube.xyz", cube + "0.5 0.5 0.5\n");
  std::string args = "delaunay " + xyz + " --stats json";
  for (const char* ext : {"node", "ele", "neigh", "face", "vtu", "mesh", "off", "ply", "obj"})
    args += " -o " + path(std::string("out/c.") + ext);
  ASSERT_EQ(run(args), 0) << err_;
  EXPECT_NE(out_.find("\"tetrahedra\": 12"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"hull_triangles\": 12"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"parallel_insertions\": 0"), std::string::npos) << out_;  // nine points: no parallel round
  EXPECT_EQ(slurp(path("out/c.ele")).rfind("12 4 0\n", 0), 0u);
  EXPECT_EQ(slurp(path("out/c.face")).rfind("12 1\n", 0), 0u);
  EXPECT_EQ(slurp(path("out/c.node")).rfind("9 3 0 0\n", 0), 0u);
  EXPECT_EQ(count_of(slurp(path("out/c.neigh")), " -1"), 12u);  // one hull face each
  EXPECT_NE(slurp(path("out/c.mesh")).find("Tetrahedra\n12\n"), std::string::npos);
  EXPECT_EQ(count_of(slurp(path("out/c.vtu")), "          10\n"), 12u);
  EXPECT_EQ(slurp(path("out/c.off")).rfind("OFF\n9 12 0\n", 0), 0u);
  ASSERT_EQ(run("check " + xyz), 0) << out_;
  EXPECT_NE(out_.find("valid Delaunay tetrahedralization"), std::string::npos);
  // Formats without tetrahedra, and the 2D ones' counterpart.
  EXPECT_EQ(run("delaunay " + xyz + " -o " + path("out/c.svg")), 2);
  EXPECT_EQ(run("delaunay " + kStair + " -o " + path("out/s.face")), 2);
  EXPECT_EQ(run("delaunay " + xyz + " --algorithm lawson_flip"), 2);
}

TEST_F(Cli, CheckOwnAndGivenTriangles) {
  ASSERT_EQ(run("check " + kStair), 0) << err_;
  EXPECT_EQ(out_.rfind("OK: 160 points", 0), 0u) << out_;
  ASSERT_EQ(run("delaunay " + kStair + " -o " + path("out/s.ele")), 0);
  ASSERT_EQ(run("check " + kStair + " --triangles " + path("out/s.ele")), 0) << out_ << err_;
  EXPECT_EQ(out_.rfind("OK: ", 0), 0u);

  // Drop the last triangle: a hole, and one fewer than the Euler count wants.
  std::string ele = slurp(path("out/s.ele"));
  ele.erase(ele.rfind('\n', ele.size() - 2) + 1);
  ele.replace(0, 3, "302");
  const std::string holed = write("holed.ele", ele);
  EXPECT_EQ(run("check " + kStair + " --triangles " + holed), 1);
  EXPECT_EQ(out_.rfind("INVALID: ", 0), 0u) << out_;
  EXPECT_NE(out_.find("not on the convex hull"), std::string::npos) << out_;

  // The square's other diagonal is as Delaunay as ours (cocircular tie); a clockwise
  // triangle and a non-Delaunay edge are not.
  const std::string square = write("sq.xy", "0 0\n1 0\n1 1\n0 1\n");
  EXPECT_EQ(run("check " + square + " --triangles " + write("a.ele", "2 3 0\n0 0 1 2\n1 0 2 3\n")), 0) << out_;
  EXPECT_EQ(run("check " + square + " --triangles " + write("b.ele", "2 3 0\n0 0 1 3\n1 1 2 3\n")), 0) << out_;
  EXPECT_EQ(run("check " + square + " --triangles " + write("c.ele", "2 3 0\n0 0 2 1\n1 0 3 2\n")), 1);
  EXPECT_NE(out_.find("clockwise"), std::string::npos) << out_;
  const std::string kite = write("kite.xy", "0 0\n4 0\n2 0.5\n2 -0.5\n");
  EXPECT_EQ(run("check " + kite + " --triangles " + write("d.ele", "2 3 0\n0 0 3 2\n1 3 1 2\n")), 0) << out_;
  EXPECT_EQ(run("check " + kite + " --triangles " + write("e.ele", "2 3 0\n0 0 3 1\n1 0 1 2\n")), 1) << out_;
  EXPECT_NE(out_.find("is not Delaunay"), std::string::npos) << out_;
  // A node number beyond the points is an input error in the .ele file.
  EXPECT_EQ(run("check " + square + " --triangles " + write("f.ele", "1 3 0\n0 0 1 9\n")), 3);
  expect_one_error_line(path("f.ele") + ":2:7: node 9 does not exist");
}

TEST_F(Cli, VoronoiCells) {
  ASSERT_EQ(run("voronoi " + kStair + " -o " + path("out/v.svg") + " -o " + path("out/c.geojson") + " -o " +
                path("out/c.off") + " --stats json"),
            0)
      << err_;
  EXPECT_EQ(outputs(), (std::vector<std::string>{"c.geojson", "c.off", "v.svg"}));
  EXPECT_EQ(count_of(slurp(path("out/c.geojson")), "\"site\":"), 160u);
  EXPECT_EQ(count_of(slurp(path("out/c.geojson")), "\"Polygon\""), 160u);
  EXPECT_NE(out_.find("\"cells\": 160"), std::string::npos) << out_;
  EXPECT_EQ(slurp(path("out/c.off")).substr(0, 4), "OFF\n");

  ASSERT_EQ(run("voronoi " + kStair + " --box 0 0 0.2 0.2 --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"box\": [0, 0, 0.2, 0.2]"), std::string::npos) << out_;
  const std::string square = write("clip.txt", "0 0\n0.5 0\n0.5 0.5\n0 0.5\n");
  ASSERT_EQ(run("voronoi " + kStair + " --clip " + square + " -o " + path("out/clip.svg")), 0) << err_;
  // A clockwise polygon is refused, as an input error of its file.
  const std::string clockwise = write("cw.txt", "0 0\n0 0.5\n0.5 0.5\n0.5 0\n");
  EXPECT_EQ(run("voronoi " + kStair + " --clip " + clockwise + " -o " + path("out/cw.svg")), 3);
  expect_one_error_line(clockwise + ":1:1: clip polygon:");
  EXPECT_FALSE(fs::exists(path("out/cw.svg")));
}

struct BadInput {
  const char* name;
  const char* file;
  const char* content;
  const char* location;  // LINE:COL
  const char* words;
};

// A proximity graph in every graph format; the tree of 160 distinct points has 159 edges, and
// the kinds nest (each edge list is a subset of the next).
TEST_F(Cli, GraphWritesEveryOutput) {
  std::string args = "graph " + kStair + " --stats json";
  for (const char* ext : {"txt", "edge", "obj", "vtu", "geojson", "svg"}) args += " -o " + path(std::string("out/g.") + ext);
  ASSERT_EQ(run(args), 0) << err_;
  EXPECT_NE(out_.find("\"edges\": 159"), std::string::npos) << out_;
  EXPECT_EQ(outputs(), (std::vector<std::string>{"g.edge", "g.geojson", "g.obj", "g.svg", "g.txt", "g.vtu"}));
  EXPECT_EQ(count_of(slurp(path("out/g.txt")), "\n"), 160u);  // a comment line and 159 edges
  EXPECT_EQ(count_of(slurp(path("out/g.obj")), "\nl "), 159u);
  EXPECT_EQ(count_of(slurp(path("out/g.geojson")), "LineString"), 159u);
  auto edges = [&](const std::string& kind) {
    EXPECT_EQ(run("graph " + kStair + " --kind " + kind + " -o " + path("out/" + kind + ".txt")), 0) << err_;
    std::istringstream in(slurp(path("out/" + kind + ".txt")));
    std::string line;
    std::vector<std::pair<int, int>> e;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') {
        int a = 0, b = 0;
        std::istringstream(line) >> a >> b;
        e.emplace_back(std::min(a, b), std::max(a, b));
      }
    std::sort(e.begin(), e.end());
    return e;
  };
  const auto nng = edges("nng"), emst = edges("emst"), rng = edges("rng"), gabriel = edges("gabriel"),
             dt = edges("delaunay");
  EXPECT_TRUE(std::includes(emst.begin(), emst.end(), nng.begin(), nng.end()));
  EXPECT_TRUE(std::includes(rng.begin(), rng.end(), emst.begin(), emst.end()));
  EXPECT_TRUE(std::includes(gabriel.begin(), gabriel.end(), rng.begin(), rng.end()));
  EXPECT_TRUE(std::includes(dt.begin(), dt.end(), gabriel.begin(), gabriel.end()));
  EXPECT_EQ(dt.size(), 462u);  // as tessera delaunay reports for this sample
  EXPECT_EQ(run("graph " + kStair + " --kind knn -k 4 --stats json"), 0);
  EXPECT_EQ(run("graph " + kStair + " --kind knn -k 0"), 2);
  EXPECT_EQ(run("graph " + kStair + " --kind mst"), 2);
  EXPECT_EQ(run("graph " + kStair + " -o " + path("out/g.ply")), 2);  // a ply holds no graph
  expect_one_error_line("tessera graph: usage error: " + path("out/g.ply"));
  EXPECT_EQ(run("delaunay " + kStair + " -o " + path("out/t.txt")), 2);  // a txt holds graphs only
  // In space: the unit cube's corners and center; the tree joins the center to all eight.
  std::string cube;
  for (int i = 0; i < 8; ++i) cube += std::to_string(i & 1) + " " + std::to_string(i >> 1 & 1) + " " + std::to_string(i >> 2) + "\n";
  const std::string xyz = write("cube.xyz", cube + "0.5 0.5 0.5\n");
  ASSERT_EQ(run("graph " + xyz + " -o " + path("out/c.txt") + " -o " + path("out/c.obj") + " --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"dimension\": 3"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"edges\": 8"), std::string::npos) << out_;
  EXPECT_EQ(count_of(slurp(path("out/c.txt")), " 8\n"), 8u);  // every edge ends at point 8
  EXPECT_NE(slurp(path("out/c.obj")).find("v 0.5 0.5 0.5\n"), std::string::npos);
}

// Values of the plane 1 + 2x + 3y at the corners and inside of the unit square: both
// methods reproduce it at every raster cell and query point inside the hull.
TEST_F(Cli, InterpolateRastersAndPoints) {
  std::string data;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double x = i / 20.0 + (i % 3 == 1 ? 0.01 : 0.0), y = j / 20.0;
      if (x > 1) continue;
      data += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(1 + 2 * x + 3 * y) + "\n";
    }
  const std::string input = write("plane.xyz", data);
  for (const char* method : {"natural", "linear"}) {
    ASSERT_EQ(run("interpolate " + input + " --method " + method + " --columns 40 -o " + path("out/p.asc") + " -o " +
                  path("out/p.png") + " --stats json"),
              0)
        << err_;
    const std::string grid = slurp(path("out/p.asc"));
    ASSERT_EQ(grid.rfind("ncols 40\nnrows 40\n", 0), 0u) << grid.substr(0, 80);
    std::istringstream in(grid);
    std::string word;
    double xll = 0, yll = 0, cell = 0, v = 0;
    in >> word >> word >> word >> word >> word >> xll >> word >> yll >> word >> cell >> word >> word;
    for (int r = 0; r < 40; ++r)
      for (int c = 0; c < 40; ++c) {
        in >> v;
        const double x = xll + (c + 0.5) * cell, y = yll + (40 - r - 0.5) * cell;
        ASSERT_NEAR(v, 1 + 2 * x + 3 * y, 1e-5) << method << " " << r << " " << c;  // the input has 6 digits
      }
    EXPECT_EQ(slurp(path("out/p.png")).substr(1, 3), "PNG");
  }
  const std::string queries = write("q.xy", "0.5 0.5\n0.25 0.75\n3 3\n");
  ASSERT_EQ(run("interpolate " + input + " --at " + queries + " -o " + path("out/v.txt")), 0) << err_;
  std::istringstream values(slurp(path("out/v.txt")));
  std::string line;
  std::getline(values, line);  // the comment
  double x = 0, y = 0, value = 0, dx = 0, dy = 0;
  values >> x >> y >> value >> dx >> dy;
  EXPECT_NEAR(value, 3.5, 1e-6);
  EXPECT_NEAR(dx, 2.0, 1e-4);
  EXPECT_NEAR(dy, 3.0, 1e-4);
  std::getline(values, line);
  std::getline(values, line);
  std::getline(values, line);
  EXPECT_EQ(line, "3 3 nan nan nan");
  // Usage: a raster only as .asc/.png, values at points only as .txt; inputs need values.
  EXPECT_EQ(run("interpolate " + input + " -o " + path("out/p.txt")), 2);
  EXPECT_EQ(run("interpolate " + input + " --at " + queries + " -o " + path("out/p.png")), 2);
  EXPECT_EQ(run("interpolate " + input + " --box 1 0 0 1 -o " + path("out/p.asc")), 2);
  EXPECT_EQ(run("interpolate " + kStair + " -o " + path("out/s.asc")), 3);  // x y only: no values
  EXPECT_EQ(outputs(), (std::vector<std::string>{"p.asc", "p.png", "v.txt"}));
}

// The measures of our triangulation and of the same triangles read back from a .ele file
// agree; a square's other diagonal is worse in every criterion printed.
TEST_F(Cli, QualityOfOursAndOfGivenTriangles) {
  ASSERT_EQ(run("quality " + kStair + " --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"triangles\": 303"), std::string::npos) << out_;
  const std::string ours = out_;
  ASSERT_EQ(run("delaunay " + kStair + " -o " + path("out/s.ele")), 0);
  ASSERT_EQ(run("quality " + kStair + " --triangles " + path("out/s.ele") + " --stats json"), 0) << err_;
  EXPECT_EQ(out_.substr(out_.find("\"triangles\":")), ours.substr(ours.find("\"triangles\":")));
  // Four points of a rectangle, slightly off so that one diagonal is Delaunay.
  const std::string rect = write("rect.xy", "0 0\n3 0\n3 1\n0 1.1\n");
  const std::string other = write("rect.ele", "2 3 0\n0 0 1 2\n1 0 2 3\n");
  ASSERT_EQ(run("quality " + rect + " --stats json"), 0);
  EXPECT_NE(out_.find("\"triangles\": 2"), std::string::npos);
  ASSERT_EQ(run("quality " + rect + " --triangles " + other + " --stats text"), 0) << err_;
  EXPECT_NE(out_.find("min_angle_degrees:"), std::string::npos);
  const std::string clockwise = write("cw.ele", "1 3 0\n0 0 2 1\n");
  EXPECT_EQ(run("quality " + rect + " --triangles " + clockwise), 3);
  EXPECT_NE(err_.find("not counter-clockwise"), std::string::npos) << err_;
}

TEST_F(Cli, EveryBadInputExits3AtItsLineAndColumnWithoutOutput) {
  const BadInput cases[] = {
      {"nan", "in.xy", "1 2\n3 nan\n", "2:3", "not a finite number: 'nan'"},
      {"inf", "in.xy", "1 2\ninf 4\n", "2:1", "not a finite number: 'inf'"},
      {"non-numeric", "in.csv", "x,y\n1,2\n3,abc\n", "3:3", "not a number: 'abc'"},
      {"wrong columns", "in.xy", "1 2\n3 4 5\n", "2:5", "expected 2 values per line"},
      {"empty file", "in.xy", "", "1:1", "the file is empty"},
      {"node count", "in.node", "3 2 0 0\n0 0 0\n1 1 0\n", "1:1", "announces 3 points but the file has 2"},
      {"out of range", "in.xy", "1e200 0\n0 0\n1 1e-200\n", "3:3", "too small next to"},
      {"geojson", "in.geojson", "{\"type\":\"Point\",\"coordinates\":[1,NaN]}", "1:34", "not a finite number"},
      {"wkt", "in.wkt", "MULTIPOINT ((1 2), (3 x))", "1:23", "not a number"},
  };
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string input = write(c.file, c.content);
    for (const std::string command : {"delaunay", "voronoi"}) {
      EXPECT_EQ(run(command + " " + input + " -o " + path("out/r.svg") + " -o " + path("out/r.off")), 3);
      expect_one_error_line(input + ":" + c.location + ": ");
      EXPECT_NE(err_.find(c.words), std::string::npos) << err_;
      EXPECT_TRUE(outputs().empty());
    }
    EXPECT_EQ(run("check " + input), 3);
    expect_one_error_line(input + ":" + c.location + ": ");
  }
  const std::string missing = path("no-such-file.xy");
  EXPECT_EQ(run("delaunay " + missing + " -o " + path("out/r.ele")), 3);
  expect_one_error_line(missing + ":1:1: cannot open: No such file or directory");
  EXPECT_TRUE(outputs().empty());
}

TEST_F(Cli, OutputErrorsExit4AndKeepOldFiles) {
  EXPECT_EQ(run("delaunay " + kStair + " -o " + path("missing-dir/t.off")), 4);
  expect_one_error_line("tessera delaunay: output error: " + path("missing-dir/t.off"));
  fs::create_directories(path("out/adir.svg"));
  EXPECT_EQ(run("delaunay " + kStair + " -o " + path("out/adir.svg")), 4);
  EXPECT_EQ(outputs(), std::vector<std::string>{"adir.svg"});
}

TEST_F(Cli, EmptyCircleAndSphere) {
  // The unit square's center (2D), and the unit cube's (3D); ids as numbered in the input.
  const std::string square = write("square.xy", "0 0\n1 0\n1 1\n0 1\n");
  ASSERT_EQ(run("empty " + square + " --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"center\": [0.5, 0.5]"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"dimension\": 2"), std::string::npos) << out_;
  std::string cube;
  for (int i = 0; i < 8; ++i) cube += std::to_string(i & 1) + " " + std::to_string(i >> 1 & 1) + " " + std::to_string(i >> 2) + "\n";
  ASSERT_EQ(run("empty " + write("cube.xyz", cube)), 0) << err_;
  EXPECT_NE(out_.find("center: [0.5, 0.5, 0.5]"), std::string::npos) << out_;
  EXPECT_NE(out_.find("radius: 0.8660254037844"), std::string::npos) << out_;
  ASSERT_EQ(run("empty " + path("cube.xyz") + " --tin"), 0) << err_;
  EXPECT_NE(out_.find("dimension: 2"), std::string::npos) << out_;
  EXPECT_EQ(run("empty " + write("bad.xy", "0 0\n1 nan\n")), 3);
}

TEST_F(Cli, VoronoiCells3D) {
  // Two points split the unit cube in halves; a third, a duplicate of the first, shares its
  // cell. Walls are -1 .. -6 as in voro++.
  const std::string points = write("p.xyz", "0.25 0.5 0.5\n0.75 0.5 0.5\n0.25 0.5 0.5\n");
  ASSERT_EQ(run("voronoi " + points + " --box 0 0 0 1 1 1 --cell-format '%i %v %s %w %n' -o " + path("out/c.txt") +
                " -o " + path("out/c.vtu") + " -o " + path("out/c.off") + " -o " + path("out/c.ply") + " --stats json"),
            0)
      << err_;
  EXPECT_EQ(outputs(), (std::vector<std::string>{"c.off", "c.ply", "c.txt", "c.vtu"}));
  const std::string text = slurp(path("out/c.txt"));
  EXPECT_EQ(count_of(text, "\n"), 3u);
  EXPECT_EQ(text.substr(0, 13), "0 0.5 6 8 -1 ");
  EXPECT_NE(text.find("\n1 0.5 6 8 "), std::string::npos) << text;
  EXPECT_NE(text.find("\n2 0.5 6 8 -1 "), std::string::npos) << text;
  EXPECT_NE(out_.find("\"cells\": 2"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"cell_volume\": 1"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"dimension\": 1"), std::string::npos) << out_;
  const std::string vtu = slurp(path("out/c.vtu"));
  EXPECT_NE(vtu.find("NumberOfCells=\"2\""), std::string::npos);
  EXPECT_EQ(count_of(vtu, "          42\n"), 2u);
  EXPECT_NE(vtu.find("Name=\"faceoffsets\""), std::string::npos);
  EXPECT_EQ(slurp(path("out/c.off")).substr(0, 4), "OFF\n");
  EXPECT_NE(slurp(path("out/c.ply")).find("element face 12"), std::string::npos);

  // The default box is the bounding box grown by a tenth of its largest side (0.05): cell 0
  // is 0.3 x 0.1 x 0.1. The default format is "%i %v %n".
  ASSERT_EQ(run("voronoi " + points + " -o " + path("out/d.txt")), 0) << err_;
  EXPECT_EQ(slurp(path("out/d.txt")).substr(0, 7), "0 0.003");
  // Bad requests: a 2D box, a broken format, a 2D-only format; nothing written.
  EXPECT_EQ(run("voronoi " + points + " --box 0 0 1 1 -o " + path("out/e.txt")), 2);
  EXPECT_EQ(run("voronoi " + points + " --box 0 0 0 1 0 1 -o " + path("out/e.txt")), 2);
  EXPECT_EQ(run("voronoi " + points + " --cell-format '%i %Q' -o " + path("out/e.txt")), 2);
  expect_one_error_line("tessera voronoi: usage error: --cell-format: cell format: unknown entry %Q");
  EXPECT_EQ(run("voronoi " + points + " -o " + path("out/e.svg")), 2);
  EXPECT_FALSE(fs::exists(path("out/e.txt")));
  EXPECT_FALSE(fs::exists(path("out/e.svg")));
  // --dimension 2 reads the same file as x y points: 2D cells.
  ASSERT_EQ(run("voronoi " + points + " --dimension 2 --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"input_dimension\": 2"), std::string::npos) << out_;
}

TEST_F(Cli, WeightedPointsGiveRegularTriangulationsAndPowerCells) {
  // Four corners of a square and a heavy center that hides a light point near it.
  const std::string square = write("w.xy", "x y w\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 0.2\n0.55 0.5 0\n");
  ASSERT_EQ(run("delaunay " + square + " --weights -o " + path("out/t.ele") + " -o " + path("out/t.svg") + " --stats json"),
            0)
      << err_;
  EXPECT_NE(out_.find("\"hidden\": 1"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"triangles\": 4"), std::string::npos) << out_;
  const tessera::TriangleSet tris = tessera::read_ele(path("out/t.ele"), 6);
  EXPECT_EQ(std::count(tris.triangles.begin(), tris.triangles.end(), 5u), 0);  // the hidden point
  // Power cells: the heavy center's cell is larger than a quarter of the box.
  ASSERT_EQ(run("voronoi " + square + " --weights --box 0 0 1 1 -o " + path("out/c.geojson") + " --stats json"), 0)
      << err_;
  EXPECT_NE(out_.find("\"hidden\": 1"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"cell_area\": 1"), std::string::npos) << out_;
  EXPECT_NE(slurp(path("out/c.geojson")).find("null"), std::string::npos);  // the hidden point's empty cell
  // Radii in 3D, with %r; the cells split the cube at the radical plane x = 0.5625.
  const std::string balls = write("b.xyz", "0.25 0.5 0.5 0.25\n0.75 0.5 0.5 0\n0.5 0.5 9 0\n0.5 9 0.5 0\n");
  ASSERT_EQ(run("voronoi " + balls + " --radii --box 0 0 0 1 1 1 --cell-format '%i %r %v' -o " + path("out/b.txt")), 0)
      << err_;
  EXPECT_EQ(slurp(path("out/b.txt")).substr(0, 20), "0 0.25 0.5625\n1 0 0.") << slurp(path("out/b.txt"));
  ASSERT_EQ(run("delaunay " + balls + " --radii -o " + path("out/b.ele")), 0) << err_;
  // Bad weighted input: exit 3 at the weight, nothing written; %r without weights: usage.
  EXPECT_EQ(run("delaunay " + write("bad.xy", "0 0 1\n1 0 nan\n") + " --weights -o " + path("out/bad.ele")), 3);
  expect_one_error_line(path("bad.xy") + ":2:5: ");
  EXPECT_EQ(run("voronoi " + write("neg.xyz", "0 0 0 1\n1 0 0 -1\n") + " --radii -o " + path("out/bad.txt")), 3);
  EXPECT_NE(err_.find("negative"), std::string::npos) << err_;
  EXPECT_EQ(run("voronoi " + write("two.xy", "0 0 1\n1 0\n") + " --weights -o " + path("out/bad.svg")), 3);
  const std::string tetrahedron = write("t.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  EXPECT_EQ(run("voronoi " + tetrahedron + " --cell-format '%r' -o " + path("out/bad.txt")), 2);
  EXPECT_NE(err_.find("%r (the radius) needs weighted points"), std::string::npos) << err_;
  EXPECT_EQ(run("delaunay " + square + " --weights --radii"), 2);
  EXPECT_FALSE(fs::exists(path("out/bad.ele")));
  EXPECT_FALSE(fs::exists(path("out/bad.txt")));
  EXPECT_FALSE(fs::exists(path("out/bad.svg")));
}

TEST_F(Cli, WeightedRealData) {
  // ../shared/data: caffeine's 23 atoms (x y z, weight = squared radius) and the fin's 206
  // weighted points (a count line, then x y w). The power cells tile their boxes.
  const fs::path data = fs::path(TESSERA_SHARED_DATA) / "weighted";
  if (!fs::exists(data / "caffeine.xyzw")) GTEST_SKIP() << data << " not found";
  ASSERT_EQ(run("voronoi " + (data / "caffeine.xyzw").string() + " --weights --box -5 -5 -5 5 5 5 --stats json"), 0)
      << err_;
  EXPECT_NE(out_.find("\"input_points\": 23"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"cell_volume\": 1000"), std::string::npos) << out_;
  ASSERT_EQ(run("voronoi " + (data / "fin_weighted.xyw").string() + " --weights --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"input_points\": 206"), std::string::npos) << out_;
  ASSERT_EQ(run("delaunay " + (data / "fin_weighted.xyw").string() + " --weights -o " + path("out/fin.off") +
                " --stats json"),
            0)
      << err_;
  EXPECT_NE(out_.find("\"hidden\": "), std::string::npos) << out_;
}

// ---------------------------------------------------------------------------------------
// tessera cdt, mesh and triangle (planar straight-line graphs)

const char* const kSquareWithHolePoly =
    "# a square with a square hole and a region\n"
    "8 2 0 1\n1 0 0 0\n2 10 0 0\n3 10 10 0\n4 0 10 0\n5 4 4 0\n6 6 4 0\n7 6 6 0\n8 4 6 0\n"
    "8 1\n1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n5 5 6 2\n6 6 7 2\n7 7 8 2\n8 8 5 2\n"
    "1\n1 5 5\n"
    "1\n1 1 1 7 0.5\n";

// The letter B as WKT: an outline with two holes (found by the even-odd rule).
const char* const kLetterB =
    "POLYGON ((0 0, 3 0, 4 1, 4 2.5, 3.4 3, 4 3.5, 4 5, 3 6, 0 6, 0 0),"
    " (1 1, 2.8 1, 3 1.5, 3 2, 2.8 2.5, 1 2.5, 1 1), (1 3.5, 2.8 3.5, 3 4, 3 4.5, 2.8 5, 1 5, 1 3.5))\n";

// Every triangle of a written .node/.ele pair is counter-clockwise and the areas add up.
double checked_area(const std::string& node, const std::string& ele) {
  const tessera::PointSet points = tessera::read_points(node);
  const tessera::TriangleSet tris = tessera::read_ele(ele, points.size());
  double area = 0;
  const auto& c = points.coordinates;
  for (std::size_t t = 0; t < tris.triangles.size(); t += 3) {
    const double* a = &c[2 * tris.triangles[t]];
    const double* b = &c[2 * tris.triangles[t + 1]];
    const double* d = &c[2 * tris.triangles[t + 2]];
    const double twice = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
    EXPECT_GT(twice, 0);
    area += twice / 2;
  }
  return area;
}

TEST_F(Cli, CdtWritesEveryOutputWithMarkers) {
  const std::string poly = write("sq.poly", kSquareWithHolePoly);
  std::string args = "cdt " + poly;
  for (const char* ext : {"node", "ele", "poly", "edge", "neigh", "vtu", "mesh", "svg"}) args += " -o " + path("out/a.") + ext;
  ASSERT_EQ(run(args), 0) << err_;
  EXPECT_EQ(outputs().size(), 8u);
  EXPECT_NEAR(checked_area(path("out/a.node"), path("out/a.ele")), 96.0, 1e-9);
  const tessera::Pslg back = tessera::read_pslg(path("out/a.poly"));  // reads out/a.node beside it
  EXPECT_EQ(back.first_index, 1u);  // numbered as the input
  EXPECT_EQ(back.segments.size(), 16u);
  EXPECT_EQ(back.holes.size(), 2u);
  EXPECT_EQ(back.regions.size(), 1u);
  for (std::size_t v = 0; v < 8; ++v) EXPECT_EQ(back.point_markers[v], v < 4 ? 5 : 2) << v;
  tessera::Cdt2 again(back.xy, back.segments, back.segment_markers);
  again.set_domain({tessera::DomainRule::enclosed, back.holes, {}});
  EXPECT_TRUE(tessera::validate(again).ok());
  EXPECT_EQ(again.triangle_count(), 8u);
  EXPECT_NE(slurp(path("out/a.ele")).find("8 3 1\n"), std::string::npos);  // the regional attribute column

  ASSERT_EQ(run("cdt " + poly + " --hull --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"triangles\": 8, "), std::string::npos) << out_;  // holes apply to the hull too (as -c)
  EXPECT_NE(out_.find("\"domain\": \"hull\""), std::string::npos) << out_;
  const std::string b = write("b.wkt", kLetterB);
  ASSERT_EQ(run("cdt " + b + " --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"domain\": \"even-odd\""), std::string::npos) << out_;
  // Crossing segments: split by default, an input error with --reject-crossings.
  const std::string x = write("x.poly", "4 2 0 0\n0 0 0\n1 2 2\n2 0 2\n3 2 0\n2 0\n0 0 1\n1 2 3\n0\n");
  ASSERT_EQ(run("cdt " + x + " --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"crossings\": 1"), std::string::npos) << out_;
  EXPECT_EQ(run("cdt " + x + " --reject-crossings -o " + path("out/x.node")), 3);
  EXPECT_FALSE(fs::exists(path("out/x.node")));
}

TEST_F(Cli, MeshReportsQualityAndWritesTheMesh) {
  const std::string b = write("b.wkt", kLetterB);
  ASSERT_EQ(run("mesh " + b + " --min-angle 30 --max-area 0.2 -o " + path("out/b.node") + " -o " + path("out/b.ele") +
                " -o " + path("out/b.svg")),
            0)
      << err_;
  EXPECT_NEAR(checked_area(path("out/b.node"), path("out/b.ele")), 24 - 0.5 * 2 - 2 * 2.5 + 0.04 * 4 - 0.2 * 0.4 * 0 + 0.0,
              3.0);
  ASSERT_EQ(run("mesh " + b + " --min-angle 30 --max-area 0.2 --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"angle_histogram_10deg\": [0, 0, 0, "), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"bad_triangles\": 0"), std::string::npos) << out_;
  // A tiny input angle cannot be fixed: the triangles left are reported with the reason.
  const std::string thin = write("thin.poly", "3 2 0 0\n1 0 0\n2 10 0\n3 10 0.01\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n");
  ASSERT_EQ(run("mesh " + thin + " --min-angle 25 --stats text"), 0) << err_;
  EXPECT_NE(out_.find("bad_triangles_why: [\"triangle"), std::string::npos) << out_;
  EXPECT_NE(out_.find("angle"), std::string::npos);
  // Conforming Delaunay and a budget.
  ASSERT_EQ(run("mesh " + b + " --conforming --min-angle 0 --stats json"), 0) << err_;
  ASSERT_EQ(run("mesh " + b + " --min-angle 33 --max-steiner 5 --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"steiner_points\": 5"), std::string::npos) << out_;
  EXPECT_EQ(run("mesh " + b + " --min-angle 70"), 2);
  // Above 34 degrees refinement ends by itself (the refinement floor), with no budget, and
  // the triangles left under the bound are reported.
  ASSERT_EQ(run("mesh " + b + " --min-angle 45 --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"bad_triangles\": "), std::string::npos) << out_;
  ASSERT_EQ(run("mesh " + b + " --min-angle 59.9 --stats text"), 0) << err_;
  const std::string sq45 = write("sq45.poly", kSquareWithHolePoly);
  ASSERT_EQ(run("triangle -pq45Q " + sq45), 0) << err_;
  EXPECT_GT(checked_area(path("sq45.1.node"), path("sq45.1.ele")), 0.0);
}

TEST_F(Cli, TriangleSwitchesWriteTrianglesFiles) {
  const std::string poly = write("out/sq.poly", kSquareWithHolePoly);
  ASSERT_EQ(run("triangle -pq30a2AenQ " + poly), 0) << err_;
  EXPECT_TRUE(out_.empty()) << out_;
  EXPECT_EQ(outputs(), (std::vector<std::string>{"sq.1.edge", "sq.1.ele", "sq.1.neigh", "sq.1.node", "sq.1.poly", "sq.poly"}));
  EXPECT_NEAR(checked_area(path("out/sq.1.node"), path("out/sq.1.ele")), 96.0, 1e-9);
  EXPECT_NE(slurp(path("out/sq.1.ele")).find(" 3 1\n"), std::string::npos);  // -A
  const tessera::Pslg back = tessera::read_pslg(path("out/sq.1.poly"));
  EXPECT_EQ(back.first_index, 1u);
  for (const int m : back.segment_markers) EXPECT_TRUE(m == 5 || m == 2) << m;
  // -a without a number: the regional limit 0.5 applies around (1, 1) only.
  ASSERT_EQ(run("triangle -paQ " + poly), 0) << err_;
  // Without -p: the points of sq.node (there is none): an input error, no output.
  fs::remove(path("out/sq.1.node"));
  EXPECT_EQ(run("triangle -Q " + poly), 3);
  EXPECT_FALSE(fs::exists(path("out/sq.1.node")));
  // Switches that are not implemented are refused, not ignored.
  for (const char* sw : {"-pYYY", "-pr", "-pv", "-pK"}) {
    EXPECT_EQ(run(std::string("triangle ") + sw + " " + poly), 2) << sw;
    EXPECT_EQ(count_of(err_, "\n"), 1u) << err_;
  }
  EXPECT_FALSE(fs::exists(path("out/sq.1.node")));
  ASSERT_EQ(run("triangle --help"), 0);
  EXPECT_NE(out_.find("3  input error"), std::string::npos);
  for (const char* sub : {"cdt", "mesh"}) {
    EXPECT_EQ(run(std::string(sub) + " --help"), 0);
    EXPECT_NE(out_.find("3  input error"), std::string::npos);
  }
}

// A square with a square hole whose vertices carry two attributes: 2x - 3y + 1 (linear, so
// interpolation must reproduce it at every Steiner point) and an arbitrary one.
const char* const kAttributedPoly =
    "8 2 2 0\n1 0 0 1 0.5\n2 4 0 9 -2\n3 4 4 -3 7\n4 0 4 -11 1.25\n5 1.5 1.5 -0.5 3\n6 2.5 1.5 1.5 -1\n"
    "7 2.5 2.5 -1.5 0\n8 1.5 2.5 -3.5 2\n"
    "8 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n"
    "1\n1 2 2\n";

// The lines of a Triangle file after its header, split into numbers.
std::vector<std::vector<double>> records(const std::string& file) {
  std::istringstream in(slurp(file));
  std::vector<std::vector<double>> out;
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> r;
    for (double v; fields >> v;) r.push_back(v);
    out.push_back(r);
  }
  return out;
}

TEST_F(Cli, TriangleCarriesVertexAttributesAndKeepsSegmentsWithY) {
  const std::string poly = write("out/at.poly", kAttributedPoly);
  ASSERT_EQ(run("triangle -pq30a0.1Q " + poly), 0) << err_;
  const std::string node = path("out/at.1.node");
  const std::string header = slurp(node).substr(0, slurp(node).find('\n'));
  EXPECT_EQ(header.substr(header.size() - 6), " 2 2 1");  // 2 attributes and the markers
  const auto rows = records(node);
  ASSERT_GT(rows.size(), 30u);
  const auto input = records(write("in.node", kAttributedPoly));  // the input's vertex lines come first
  for (std::size_t v = 0; v < rows.size(); ++v) {
    ASSERT_EQ(rows[v].size(), 6u) << v;  // number x y a0 a1 marker
    const double x = rows[v][1], y = rows[v][2];
    if (v < 8) {
      EXPECT_EQ(rows[v][3], input[v][3]) << v;  // bit for bit
      EXPECT_EQ(rows[v][4], input[v][4]) << v;
    } else {
      EXPECT_NEAR(rows[v][3], 2 * x - 3 * y + 1, 1e-9) << v;
      EXPECT_GE(rows[v][4], -2 - 1e-12) << v;  // a convex combination of the inputs' values
      EXPECT_LE(rows[v][4], 7 + 1e-12) << v;
    }
  }
  // -Y: no Steiner point on the boundary (all 8 segments bound the domain here): the
  // output .poly lists the 8 segments whole; without -Y they are split.
  auto segments_out = [&] { return tessera::read_pslg(path("out/at.1.poly")).segments.size() / 2; };
  EXPECT_GT(segments_out(), 8u);
  for (const char* sw : {"-pq30a0.1YQ", "-pq30a0.1YYQ"}) {
    ASSERT_EQ(run(std::string("triangle ") + sw + " " + poly), 0) << err_;
    EXPECT_EQ(segments_out(), 8u) << sw;
    EXPECT_NEAR(checked_area(node, path("out/at.1.ele")), 15.0, 1e-9) << sw;
  }
  // The same through tessera mesh.
  ASSERT_EQ(run("mesh " + poly + " --min-angle 30 --max-area 0.1 --no-steiner-on boundary -o " + path("out/m.poly") +
                " -o " + path("out/m.node")),
            0)
      << err_;
  EXPECT_EQ(tessera::read_pslg(path("out/m.poly")).segments.size(), 16u);
  EXPECT_EQ(tessera::read_pslg(path("out/m.node")).attribute_count, 2u);
  EXPECT_EQ(run("mesh " + poly + " --no-steiner-on holes"), 2);
}

TEST_F(Cli, MalformedPslgExits3AtItsLineWithoutOutput) {
  struct Case {
    const char* name;
    const char* text;
    const char* where;  // the start of the one error line
  };
  const Case cases[] = {
      {"count.poly", "4 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 2\n0\n", ":5:1: vertex number 1 out of sequence"},
      {"segs.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n0\n", ":7:2: expected 3 fields"},
      {"endpoint.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 7\n0\n", ":6:5: segment 1: endpoint 7 does not exist"},
      {"hole.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n1\n1 5 5\n", ":10:1: hole 1 at (5, 5) lies outside"},
      {"region.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n1\n1 -1 -1 2 0.1\n", ":11:1: region 1 at"},
      {"open.wkt", "POLYGON ((0 0, 1 0, 1 1, 0 1))", ":1:10: ring 1 of polygon 1 is not closed"},
      {"open.geojson", R"({"type": "MultiPolygon", "coordinates": [[[[0,0],[1,0],[1,1],[0,0]]], [[[5,5],[6,5],[6,6]]]]})",
       ":1:72: ring 1 of polygon 2 is not closed"},
      {"nan.poly", "3 2 0 0\n1 0 0\n2 nan 0\n3 0 1\n0 0\n0\n", ":3:3:"},
      {"attribute.poly", "3 2 1 0\n1 0 0 0.5\n2 1 0 x\n3 0 1 1\n0 0\n0\n", ":3:7:"},
      {"attributes.poly", "3 2 2 0\n1 0 0 0.5 1\n2 1 0 1\n3 0 1 1 2\n0 0\n0\n", ":3:8: expected 5 fields"},
  };
  for (const Case& c : cases) {
    const std::string input = write(c.name, c.text);
    for (const std::string cmd : {"cdt", "mesh"}) {
      EXPECT_EQ(run(cmd + " " + input + " -o " + path("out/r.node") + " -o " + path("out/r.ele")), 3) << c.name << err_;
      expect_one_error_line(input + c.where);
      EXPECT_TRUE(outputs().empty()) << c.name;
    }
  }
  // The same through Triangle's command line.
  const std::string bad = write("out/bad.poly", cases[2].text);
  EXPECT_EQ(run("triangle -pQ " + bad), 3);
  expect_one_error_line(bad + cases[2].where);
  EXPECT_EQ(outputs(), std::vector<std::string>{"bad.poly"});
}

// ---------------------------------------------------------------------------------------
// tessera alpha

TEST_F(Cli, AlphaWritesTheShapeSpectrumAndPersistence) {
  // A unit cube's corners and centre: the 12 tetrahedra of the centre all have alpha^2 9/16
  // (the sphere through the centre and a half face).
  std::string cube;
  for (int i = 0; i < 8; ++i) cube += std::to_string(i & 1) + " " + std::to_string(i >> 1 & 1) + " " + std::to_string(i >> 2) + "\n";
  const std::string input = write("cube.xyz", cube + "0.5 0.5 0.5\n");
  ASSERT_EQ(run("alpha " + input + " --alpha 0.75 -o " + path("out/s.off") + " -o " + path("out/s.ply") +
                " --spectrum " + path("out/spectrum.txt") + " --persistence " + path("out/pairs.txt") +
                " --stats json"),
            0)
      << err_;
  EXPECT_EQ(outputs(), (std::vector<std::string>{"pairs.txt", "s.off", "s.ply", "spectrum.txt"}));
  // The whole cube: its 12 boundary triangles, regular, no singular simplex, one component.
  EXPECT_NE(out_.find("\"boundary_facets\": 12"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"singular_facets\": 0"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"solid_components\": 1"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"vertices_on_boundary\": 8"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"vertices_inside\": 1"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"betti\": [1, 0, 0]"), std::string::npos) << out_;
  const std::string off = slurp(path("out/s.off"));
  EXPECT_EQ(off.rfind("OFF\n9 12 0\n", 0), 0u) << off;
  // The last value of the spectrum is the tetrahedra's; the one essential H0 class.
  const std::string spectrum = slurp(path("out/spectrum.txt"));
  EXPECT_EQ(spectrum.substr(spectrum.rfind('\n', spectrum.size() - 2) + 1), "0.5625\n") << spectrum;
  EXPECT_EQ(spectrum.rfind("0\n", 0), 0u) << spectrum;
  EXPECT_NE(slurp(path("out/pairs.txt")).find("0 0 inf\n"), std::string::npos);
}

TEST_F(Cli, AlphaOptimalOnAScanAndBadUsage) {
  const fs::path bunny = fs::path(TESSERA_SHARED_DATA) / "points3" / "bunny_1000.txt";
  if (!fs::exists(bunny)) GTEST_SKIP() << bunny << " not found";
  ASSERT_EQ(run("alpha " + bunny.string() + " --optimal -o " + path("out/b.obj") + " --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"solid_components\": 1"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"vertices_on_boundary\": "), std::string::npos) << out_;
  // Usage: a shape without an alpha, both choices, a negative squared radius, k < 1, a
  // format that holds no surface.
  EXPECT_EQ(run("alpha " + bunny.string() + " -o " + path("out/c.off")), 2);
  EXPECT_EQ(run("alpha " + bunny.string() + " --alpha 1 --optimal"), 2);
  EXPECT_EQ(run("alpha " + bunny.string() + " --alpha -1 -o " + path("out/c.off")), 2);
  expect_one_error_line("tessera alpha: usage error:");
  EXPECT_EQ(run("alpha " + bunny.string() + " --optimal --components 0"), 2);
  EXPECT_EQ(run("alpha " + bunny.string() + " --alpha 1 -o " + path("out/c.svg")), 2);
  // An alpha below every value: a valid, empty shape with a warning.
  ASSERT_EQ(run("alpha " + bunny.string() + " --alpha 0 --mode regularized -o " + path("out/e.off")), 0) << err_;
  EXPECT_NE(err_.find("warning"), std::string::npos) << err_;
  EXPECT_EQ(slurp(path("out/e.off")).rfind("OFF\n1000 0 0\n", 0), 0u);
}

TEST_F(Cli, AlphaManifoldSplitsThePinches) {
  const fs::path bunny = fs::path(TESSERA_SHARED_DATA) / "points3" / "bunny_1000.txt";
  if (!fs::exists(bunny)) GTEST_SKIP() << bunny << " not found";
  ASSERT_EQ(run("alpha " + bunny.string() + " --optimal --manifold -o " + path("out/m.off") + " --stats json"), 0)
      << err_;
  // The bunny's optimal shape pinches (the regularized boundary has edges of more than two
  // triangles); the manifold one has none left, over copies of the pinched points.
  EXPECT_NE(out_.find("\"non_manifold\": 0"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"mode\": \"regularized\""), std::string::npos) << out_;
  EXPECT_EQ(out_.find("\"split_edges\": 0,"), std::string::npos) << out_;
  // OFF: "n f 0", every edge in two triangles, once each way.
  std::istringstream off(slurp(path("out/m.off")));
  std::string magic;
  std::size_t n = 0, f = 0, e = 0;
  off >> magic >> n >> f >> e;
  for (std::size_t i = 0; i < 3 * n; ++i) {
    double x;
    off >> x;
  }
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t i = 0; i < f; ++i) {
    int three, a, b, c;
    off >> three >> a >> b >> c;
    ++directed[{a, b}], ++directed[{b, c}], ++directed[{c, a}];
  }
  ASSERT_GT(f, 0u);
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
  EXPECT_EQ(run("alpha " + bunny.string() + " --optimal --manifold --mode general -o " + path("out/g.off")), 2);
  expect_one_error_line("tessera alpha: usage error:");
}

TEST_F(Cli, AlphaUnionOfBalls) {
  // Two crossing unit balls (a lens of 5 pi / 12) and a far small one, weighted.
  const std::string input = write("balls.xyzw", "0 0 0 1\n1 0 0 1\n0.3 5 0 0.01\n0.2 0.1 7 0.01\n");
  ASSERT_EQ(run("alpha " + input + " --weights --union " + path("out/u.txt") + " --stats json"), 0) << err_;
  const std::size_t at = out_.find("\"union_volume\": ");
  ASSERT_NE(at, std::string::npos) << out_;
  const double volume = std::stod(out_.substr(at + 16));
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(volume, 8 * pi / 3 - 5 * pi / 12 + 8 * pi / 3 * 1e-3, 1e-12);
  const std::string table = slurp(path("out/u.txt"));
  EXPECT_EQ(table.rfind("# id area volume", 0), 0u) << table;
  EXPECT_NE(table.find("\n3 "), std::string::npos) << table;
  EXPECT_NE(table.find("# total "), std::string::npos) << table;
  // Unweighted points need the balls' radius.
  const std::string plain = write("p.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  EXPECT_EQ(run("alpha " + plain + " --union " + path("out/v.txt")), 2);
  ASSERT_EQ(run("alpha " + plain + " --alpha 0.36 --union " + path("out/v.txt")), 0) << err_;
}

TEST_F(Cli, AlphaBadInputExits3WithoutOutput) {
  const std::string input = write("bad.xyz", "0 0 0\n1 0 nan\n0 1 0\n");
  EXPECT_EQ(run("alpha " + input + " --alpha 1 -o " + path("out/s.off")), 3);
  expect_one_error_line(input + ":2:5:");
  const std::string weighted = write("w.xyzw", "0 0 0 1\n1 0 0\n");
  EXPECT_EQ(run("alpha " + weighted + " --weights --alpha 1 -o " + path("out/s.off")), 3);
  EXPECT_TRUE(outputs().empty());
}

TEST_F(Cli, ReconstructCurves) {
  // A square's corners and edge midpoints, out of order: the crust is the octagon.
  const std::string input = write("sq.xy", "0 0\n2 2\n1 0\n0 2\n2 0\n1 2\n0 1\n2 1\n");
  for (const char* method : {"crust", "nn-crust"}) {
    ASSERT_EQ(run(std::string("reconstruct ") + input + " --method " + method + " -o " + path("out/c.svg") +
                  " --curves " + path("out/c.txt") + " --stats json"),
              0)
        << err_;
    EXPECT_NE(out_.find("\"closed_curves\": 1"), std::string::npos) << out_;
    EXPECT_NE(out_.find("\"edges\": 8"), std::string::npos) << out_;
    EXPECT_EQ(slurp(path("out/c.txt")), "# 1 curves: \"closed\" or \"open\", then the point numbers in order\n"
                                        "closed 0 2 4 7 1 5 3 6\n");
  }
  // Points in space give a surface: a closed manifold through a sphere's samples.
  std::string sphere;
  for (int i = 0; i < 400; ++i) {
    const double z = 1 - (2 * i + 1.0) / 400, r = std::sqrt(1 - z * z), a = 2.399963229728653 * i;
    sphere += std::to_string(r * std::cos(a)) + " " + std::to_string(r * std::sin(a)) + " " + std::to_string(z) + "\n";
  }
  const std::string ball = write("sphere.xyz", sphere);
  ASSERT_EQ(run("reconstruct " + ball + " -o " + path("out/s.off") + " --stats json"), 0) << err_;
  EXPECT_NE(out_.find("\"method\": \"cocone\""), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"samples_on_surface\": 400"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"triangles\": 796"), std::string::npos) << out_;  // 2 V - 4, genus 0
  EXPECT_EQ(slurp(path("out/s.off")).rfind("OFF", 0), 0u);
  // Curves need the plane, surfaces space; coplanar points in space have no surface; a NaN
  // is an input error at its place; no output in any of these.
  EXPECT_EQ(run("reconstruct " + ball + " --method crust -o " + path("out/d.off")), 2);
  EXPECT_EQ(run("reconstruct " + input + " --method cocone -o " + path("out/d.svg")), 2);
  const std::string flat = write("flat.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n");
  EXPECT_EQ(run("reconstruct " + flat + " -o " + path("out/d.off")), 2);
  EXPECT_EQ(run("reconstruct " + ball + " -o " + path("out/d.svg")), 2);
  EXPECT_FALSE(std::filesystem::exists(path("out/d.off")));
  const std::string bad = write("bad.xy", "0 0\n1 nan\n");
  EXPECT_EQ(run("reconstruct " + bad + " -o " + path("out/e.svg")), 3);
  expect_one_error_line(bad + ":2:3:");
  EXPECT_FALSE(std::filesystem::exists(path("out/d.svg")));
  EXPECT_FALSE(std::filesystem::exists(path("out/e.svg")));
}

}  // namespace
}  // namespace tessera::test
