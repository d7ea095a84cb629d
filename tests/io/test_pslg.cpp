// Planar straight-line graph input (.poly, .node + .edge, WKT and GeoJSON polygons) and the
// constrained-triangulation writers, read back and validated.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tessera/cdt2.hpp"
#include "tessera/error.hpp"
#include "tessera/io.hpp"

namespace tessera::test {
namespace {

namespace fs = std::filesystem;

const char* kSquareWithHole =
    "# a square with a square hole\n"
    "8 2 0 1\n1 0 0 0\n2 10 0 0\n3 10 10 0\n4 0 10 0\n5 4 4 0\n6 6 4 0\n7 6 6 0\n8 4 6 0\n"
    "8 1\n1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n5 5 6 2\n6 6 7 2\n7 7 8 2\n8 8 5 2\n"
    "1\n1 5 5\n"
    "1\n1 1 1 7 0.5\n";

// The message of the InputError that parsing `text` as `name` throws.
std::string error_of(const std::string& text, const std::string& name) {
  try {
    (void)parse_pslg(text, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Pslg, PolyWithHolesRegionsAndMarkers) {
  const Pslg g = parse_pslg(kSquareWithHole, "sq.poly");
  EXPECT_EQ(g.size(), 8u);
  EXPECT_EQ(g.first_index, 1u);
  ASSERT_EQ(g.segments.size(), 16u);
  EXPECT_EQ(g.segments[0], 0u);
  EXPECT_EQ(g.segments[1], 1u);
  EXPECT_EQ(g.segment_markers[0], 5);
  EXPECT_EQ(g.segment_markers[7], 2);
  ASSERT_EQ(g.holes.size(), 2u);
  ASSERT_EQ(g.regions.size(), 1u);
  EXPECT_EQ(g.regions[0].attribute, 7);
  EXPECT_EQ(g.regions[0].max_area, 0.5);
  EXPECT_EQ(g.hole_locations[0].line, 21u);
  EXPECT_FALSE(g.polygons);

  Cdt2 cdt(g.xy, g.segments, g.segment_markers);
  cdt.set_domain({DomainRule::enclosed, g.holes, {{1, 1, 7, 0.5}}});
  EXPECT_TRUE(validate(cdt).ok());
  EXPECT_EQ(cdt.triangle_count(), 8u);
}

TEST(Pslg, VertexAttributesAreReadAndWritten) {
  const char* text = "3 2 2 1\n0 0 0 1.5 -2 1\n1 1 0 2.5 0 1\n2 0 1 3.5 4 0\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n";
  const Pslg g = parse_pslg(text, "t.poly");
  ASSERT_EQ(g.attribute_count, 2u);
  EXPECT_EQ(g.point_attributes, (std::vector<double>{1.5, -2, 2.5, 0, 3.5, 4}));
  EXPECT_EQ(g.point_markers, (std::vector<int>{1, 1, 0}));
  Cdt2 cdt(g.xy, g.segments);
  cdt.set_vertex_attributes(g.attribute_count, g.point_attributes);
  cdt.insert(0.25, 0.25);  // barycentric: (1 - 0.25 - 0.25, 0.25, 0.25)
  const fs::path dir = fs::temp_directory_path() / ("tessera-attr-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_cdt((dir / "t.node").string(), cdt);
  const Pslg back = read_pslg((dir / "t.node").string());
  fs::remove_all(dir);
  ASSERT_EQ(back.attribute_count, 2u);
  ASSERT_EQ(back.point_attributes.size(), 8u);
  EXPECT_EQ(std::vector<double>(back.point_attributes.begin(), back.point_attributes.begin() + 6), g.point_attributes);
  EXPECT_NEAR(back.point_attributes[6], 0.5 * 1.5 + 0.25 * 2.5 + 0.25 * 3.5, 1e-15);
  EXPECT_NEAR(back.point_attributes[7], 0.5 * -2 + 0.25 * 0 + 0.25 * 4, 1e-15);
  EXPECT_NE(error_of("2 2 1 0\n0 0 0 inf\n1 1 0 1\n0 0\n0\n", "a.poly").find("a.poly:2:7:"), std::string::npos);
}

TEST(Pslg, MalformedPolyNamesLineAndColumn) {
  // Wrong vertex count (one line short): the segment header is read as a vertex.
  EXPECT_EQ(error_of("3 2 0 0\n1 0 0\n2 1 0\n1 0\n0\n", "a.poly").rfind("a.poly:4:1: vertex number 1 out of sequence", 0), 0u)
      << error_of("3 2 0 0\n1 0 0\n2 1 0\n1 0\n0\n", "a.poly");
  // A segment endpoint that does not exist.
  EXPECT_EQ(error_of("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 4\n0\n", "b.poly").rfind("b.poly:6:5: segment 1: endpoint 4 does not exist", 0), 0u)
      << error_of("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 4\n0\n", "b.poly");
  // A hole line without y.
  EXPECT_EQ(error_of("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n0 0\n1\n1 0.5\n", "c.poly").rfind("c.poly:7:", 0), 0u);
  // Not a number.
  EXPECT_EQ(error_of("3 2 0 0\n1 0 0\n2 x 0\n3 0 1\n0 0\n0\n", "d.poly").rfind("d.poly:3:3:", 0), 0u);
  // Extra fields on a segment line.
  EXPECT_EQ(error_of("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 2 7\n0\n", "e.poly").rfind("e.poly:6:7:", 0), 0u);
  // A line after the regions.
  EXPECT_EQ(error_of("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n0 0\n0\n0\n5 5\n", "f.poly").rfind("f.poly:8:1:", 0), 0u);
  // 3D vertices.
  EXPECT_EQ(error_of("3 3 0 0\n", "g.poly").rfind("g.poly:1:3:", 0), 0u);
}

TEST(Pslg, PolyWithoutVerticesReadsTheNodeBesideIt) {
  const fs::path dir = fs::temp_directory_path() / ("tessera-pslg-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "t.node") << "4 2 0 1\n0 0 0 1\n1 1 0 1\n2 1 1 1\n3 0 1 1\n";
  std::ofstream(dir / "t.poly") << "0 2 0 0\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n";
  const Pslg g = read_pslg((dir / "t.poly").string());
  EXPECT_EQ(g.size(), 4u);
  EXPECT_EQ(g.first_index, 0u);
  EXPECT_EQ(g.point_markers[2], 1);
  EXPECT_EQ(g.segments.size(), 8u);
  // .node + .edge
  std::ofstream(dir / "u.node") << "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n";
  std::ofstream(dir / "u.edge") << "2 1\n1 1 2 3\n2 2 3 4\n";
  const Pslg h = read_pslg((dir / "u.node").string());
  EXPECT_EQ(h.segments, (std::vector<std::uint32_t>{0, 1, 1, 2}));
  EXPECT_EQ(h.segment_markers, (std::vector<int>{3, 4}));
  std::ofstream(dir / "v.node") << "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n";
  std::ofstream(dir / "v.edge") << "1 0\n1 1 9\n";
  try {
    (void)read_pslg((dir / "v.node").string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "v.edge").string());
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(e.column(), 5u);
  }
  // The .node a .poly with 0 vertices needs is missing.
  std::ofstream(dir / "w.poly") << "0 2 0 0\n0 0\n0\n";
  EXPECT_THROW((void)read_pslg((dir / "w.poly").string()), InputError);
  fs::remove_all(dir);
}

TEST(Pslg, WktAndGeoJsonPolygonsWithHoles) {
  const std::string wkt = "MULTIPOLYGON (((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 6 4, 6 6, 4 6, 4 4)), ((20 0, 21 0, 20 1, 20 0)))";
  const Pslg g = parse_pslg(wkt, "p.wkt");
  EXPECT_TRUE(g.polygons);
  EXPECT_EQ(g.size(), 11u);
  EXPECT_EQ(g.segments.size(), 22u);
  Cdt2 cdt(g.xy, g.segments);
  cdt.set_domain({DomainRule::even_odd, {}, {}});
  EXPECT_TRUE(validate(cdt).ok());
  EXPECT_EQ(cdt.triangle_count(), 8u + 1u);

  const std::string json =
      R"({"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[0,0],[4,0],[4,4],[0,4],[0,0]], [[1,1],[2,1],[2,2],[1,1]]]}})";
  const Pslg j = parse_pslg(json, "p.geojson");
  EXPECT_EQ(j.size(), 7u);
  EXPECT_EQ(j.segments.size(), 14u);

  // Open rings are refused, naming the ring, at its start.
  const std::string open = error_of("POLYGON ((0 0, 1 0, 1 1, 0 0), (0.2 0.1, 0.8 0.1, 0.8 0.7))", "o.wkt");
  EXPECT_EQ(open.rfind("o.wkt:1:32: ring 2 of polygon 1 is not closed", 0), 0u) << open;
  const std::string open_json = error_of(R"({"type": "Polygon", "coordinates": [[[0,0],[4,0],[4,4]]]})", "o.geojson");
  EXPECT_EQ(open_json.rfind("o.geojson:1:37: ring 1 of polygon 1 is not closed", 0), 0u) << open_json;
  EXPECT_NE(error_of("POLYGON ((0 0, 1 0, 0 0))", "t.wkt").find("a ring needs 3"), std::string::npos);
  EXPECT_NE(error_of("LINESTRING (0 0, 1 1)", "l.wkt").find("neither a polygon"), std::string::npos);
  // Points files are still refused polygons.
  EXPECT_THROW((void)parse_points("POLYGON ((0 0, 1 0, 1 1, 0 0))", "x.wkt"), InputError);
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Pslg, WritersRoundTrip) {
  const Pslg g = parse_pslg(kSquareWithHole, "sq.poly");
  Cdt2 cdt(g.xy, g.segments, g.segment_markers);
  cdt.set_domain({DomainRule::enclosed, g.holes, {{1, 1, 7, 0.5}}});
  const fs::path dir = fs::temp_directory_path() / ("tessera-pslgw-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CdtWriteOptions o;
  o.first_index = 1;
  o.attributes = true;
  for (const char* ext : {"node", "ele", "poly", "edge", "neigh", "vtu", "mesh", "svg"})
    write_cdt((dir / (std::string("m.") + ext)).string(), cdt, o);
  const PointSet nodes = read_points((dir / "m.node").string());
  EXPECT_EQ(nodes.size(), 8u);
  EXPECT_EQ(nodes.first_index, 1u);
  const TriangleSet ele = read_ele((dir / "m.ele").string(), nodes.size());
  EXPECT_EQ(ele.triangles.size(), 24u);
  // The written .poly names the .node beside it; read back, it is the same PSLG.
  const Pslg back = read_pslg((dir / "m.poly").string());
  EXPECT_EQ(back.size(), 8u);
  EXPECT_EQ(back.segments.size(), 16u);
  EXPECT_EQ(back.holes, g.holes);
  ASSERT_EQ(back.regions.size(), 1u);
  EXPECT_EQ(back.point_markers[0], 5);  // on a segment marked 5
  EXPECT_EQ(back.point_markers[4], 2);
  int outer = 0, inner = 0;
  for (const int m : back.segment_markers) (m == 5 ? outer : m == 2 ? inner : outer) += m == 5 || m == 2 ? 1 : 100;
  EXPECT_EQ(outer, 4);
  EXPECT_EQ(inner, 4);
  const std::string edge = slurp(dir / "m.edge");
  EXPECT_EQ(edge.rfind("16 1\n", 0), 0u);  // every edge of the 8 triangles: (3*8 + 8) / 2
  EXPECT_NE(slurp(dir / "m.ele").find(" 7\n"), std::string::npos);  // the regional attribute
  EXPECT_NE(slurp(dir / "m.mesh").find("Triangles\n8\n"), std::string::npos);
  EXPECT_NE(slurp(dir / "m.vtu").find("Name=\"region\""), std::string::npos);
  EXPECT_NE(slurp(dir / "m.svg").find("id=\"triangles\""), std::string::npos);
  EXPECT_THROW(write_cdt((dir / "m.txt").string(), cdt), OutputError);
  EXPECT_FALSE(fs::exists(dir / "m.txt"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tessera::test
