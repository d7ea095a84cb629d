// Reading point files and writing triangulations and Voronoi cells.
//
// Input is parsed and checked once, here, at the edge (DESIGN.md, "The idea in one picture"):
// every problem is an InputError naming the file, the 1-based line and column (in characters)
// and what is wrong, and the values that come out are finite and inside the kernel's range
// (range.hpp), so the core never re-checks them.
//
// Point formats (chosen from the file name's extension unless ReadOptions::format says):
//   text     .xy .xyz .txt .csv .pts and anything unknown: 2 or 3 numbers per line, separated
//            by white space or commas; '#' starts a comment; lines before the first data line
//            whose first field is not a number are headers and skipped; a first data line
//            holding one integer alone is a point count (CGAL's .xyz files) and must match.
//            Weighted (ReadOptions::weights): "x y w" or "x y z w", the weight (or radius)
//            right after the coordinates.
//   node     .node (Triangle, TetGen): header "n dim [attributes [markers]]", then
//            "index x y [z] [attributes] [marker]"; indices start at 0 or 1 and are consecutive.
//            Weighted: the first attribute is the weight, as TetGen's -w reads it.
//   geojson  .geojson .json: Point and MultiPoint geometries, bare or inside Feature,
//            FeatureCollection and GeometryCollection (features with a null geometry are skipped).
//   wkt      .wkt: POINT and MULTIPOINT (both "MULTIPOINT (1 2, 3 4)" and
//            "MULTIPOINT ((1 2), (3 4))"), Z/M/ZM tags, EMPTY, GEOMETRYCOLLECTION, one or more
//            geometries per file.
//
// Output formats (chosen from the extension unless WriteOptions::format says):
//   node ele neigh edge   Triangle's files, one file per extension. Numbering starts at
//                         WriteOptions::first_index (0 by default; Triangle's own rule is "as in
//                         the input .node", which PointSet::first_index carries); "no neighbour"
//                         is -1 as in Triangle. .node and .edge carry boundary markers (1 on the hull).
//   off obj vtu           OFF, Wavefront OBJ (1-based, as OBJ requires), VTK XML UnstructuredGrid (ascii).
//   ply / ply-binary      PLY, ascii or binary_little_endian; ".ply" means ascii.
//   svg                   a picture scaled to about 1000 px, y pointing up.
//   geojson               a FeatureCollection of Polygons: one per triangle (property "triangle")
//                         or one per input point's Voronoi cell (property "site"); of
//                         LineStrings for graphs.
//   face mesh             tetrahedralizations only: TetGen's hull faces, medit's .mesh.
//   txt                   graphs only: one "a b" line per edge (0-based point indices).
//   asc png               rasters only (write_raster): ESRI ASCII grid, PNG picture.
// Mesh vertices are the input points, so vertex ids equal input indices (merged duplicates
// appear as unused vertices); heights given in WriteOptions::z become the z coordinate.
//
// Every write goes to a temporary file in the target's directory that is renamed over the
// target only once complete: an error never leaves a half-written file behind.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tessera/alpha.hpp"
#include "tessera/error.hpp"

namespace tessera {

class Cdt2;
class Delaunay2;
class Delaunay3;
class Regular2;
class Regular3;
class Voronoi3;
struct Interpolated;
struct Polyline;

// An output file could not be created or written.
class OutputError : public Error {
public:
  using Error::Error;
};

// ---------------------------------------------------------------------------------------
// Reading points

enum class PointFormat { automatic, text, node, geojson, wkt, ply };

// The format a file name's extension implies (text for an unknown extension).
PointFormat point_format_for(std::string_view path);
// A format by name: "text" (also "xy", "xyz", "csv", "txt"), "node", "geojson" ("json"), "wkt".
std::optional<PointFormat> parse_point_format(std::string_view name);
std::string_view point_format_name(PointFormat format);

// What a weighted point file carries after the coordinates (text) or as its first
// attribute (.node): nothing, the weight w itself, or a radius r >= 0 (w = r^2).
enum class WeightColumn { none, weight, radius };

struct ReadOptions {
  PointFormat format = PointFormat::automatic;
  // 0: from the data (2 or 3 values per point, the same for every point; weighted, 3 or 4
  // values: the last is the weight). 2 or 3: take that many leading values of each point
  // (and, weighted, the weight after them) and ignore the rest (for example x y of x y z
  // files).
  int dimension = 0;
  // Weighted points (text and .node files; GeoJSON and WKT have no weights: InputError).
  WeightColumn weights = WeightColumn::none;
};

struct PointSet {
  std::vector<double> coordinates;  // point i is coordinates[dimension*i .. dimension*i + dimension)
  int dimension = 2;                // 2 or 3
  // The number of the first point in the file: 0 or 1 for .node files, 0 for the others.
  std::uint32_t first_index = 0;
  // One weight per point when ReadOptions::weights asked for them (radii squared); empty
  // otherwise.
  std::vector<double> weights;

  std::size_t size() const noexcept { return coordinates.size() / static_cast<std::size_t>(dimension); }
  // x0, y0, x1, y1, ...: the points in the plane (z dropped).
  std::vector<double> xy() const;
  // The third coordinate of every point; empty when dimension is 2.
  std::vector<double> z() const;
};

// Reads a whole file. Throws InputError (with file, line and column) on every problem: a
// missing or unreadable file (reported at 1:1), no points, a field that is not a number, NaN
// or infinity (also spelled "nan", "inf"), a number beyond the double range, a wrong number
// of values, a .node count that disagrees with its lines, values outside the kernel's range
// (weights by their square root), a missing weight column or .node attribute, a negative
// radius or one whose square overflows.
PointSet read_points(const std::string& path, const ReadOptions& options = {});
// The same on text already in memory; `name` is the file name used in messages and, with
// PointFormat::automatic, to choose the format.
PointSet parse_points(std::string_view text, const std::string& name, const ReadOptions& options = {});

// Triangles read from a Triangle .ele file, as 0-based indices into the points.
struct TriangleSet {
  std::vector<std::uint32_t> triangles;  // three corners per triangle, as listed in the file
  std::uint32_t first_index = 0;         // the file's own numbering base (its first triangle number)
};

// Reads a .ele file whose node numbers refer to `point_count` points numbered from the
// file's first triangle number (Triangle numbers nodes and triangles alike). Only the three
// corners of 6-node triangles are kept. Throws InputError as read_points does, also for a
// node number outside the points.
TriangleSet read_ele(const std::string& path, std::size_t point_count);
TriangleSet parse_ele(std::string_view text, const std::string& name, std::size_t point_count);

// ---------------------------------------------------------------------------------------
// Planar straight-line graphs: the input of constrained triangulations and meshes (cdt2.hpp)
//
//   poly     .poly (Triangle): "n 2 attributes markers" and n vertex lines "number x y
//            [attributes] [marker]" (n = 0: the
//            vertices are in the .node file beside it), "m markers" and m segment lines
//            "number a b [marker]", "h" and h hole lines "number x y", and optionally "r" and r
//            region lines "number x y attribute [max_area]" (without max_area, Triangle's
//            reading: the attribute is also the area limit). '#' comments, blank lines.
//   node     .node with the .edge file beside it, if there is one, as its segments.
//   wkt      POLYGON and MULTIPOLYGON (also POINT/MULTIPOINT as free vertices), every ring
//   geojson  closed (last position equal to the first); Polygon and MultiPolygon likewise.
//            Each ring becomes a closed chain of segments; holes come from the even-odd rule
//            (Pslg::polygons), so inner rings need no hole points.
struct PslgRegion {
  double x = 0.0, y = 0.0;
  double attribute = 0.0;
  double max_area = -1.0;  // <= 0: no limit
};

struct Pslg {
  std::vector<double> xy;                 // x, y per vertex
  std::vector<int> point_markers;         // one per vertex (0 where the file has none)
  std::size_t attribute_count = 0;        // vertex attributes of a .poly/.node, per vertex
  std::vector<double> point_attributes;   // attribute_count per vertex, vertex by vertex
  std::vector<std::uint32_t> segments;    // endpoint pairs, 0-based
  std::vector<int> segment_markers;       // one per segment (0 where the file has none)
  std::vector<double> holes;              // hole seed points, x, y interleaved
  std::vector<PslgRegion> regions;
  std::uint32_t first_index = 0;          // the file's numbering base (0 or 1)
  bool polygons = false;                  // rings of polygons: the domain is the even-odd rule's
  // Where each hole and region is given, for problems found once triangulated (a seed
  // outside the triangulation).
  struct Location {
    std::string file;
    std::size_t line = 0, column = 0;
  };
  std::vector<Location> hole_locations, region_locations;

  std::size_t size() const noexcept { return xy.size() / 2; }
};

// Reads a PSLG by the path's extension (.poly, .node [+ .edge], .wkt, .geojson/.json).
// Throws InputError "FILE:LINE:COL: what" on every problem: wrong counts, a segment endpoint
// that does not exist, an open ring, a number that is not one, values outside the kernel's
// range (a missing .node or .edge file named by the .poly's conventions: at 1:1).
Pslg read_pslg(const std::string& path);
// The same on text in memory (a .poly with 0 vertices still reads the .node beside `name`).
Pslg parse_pslg(std::string_view text, const std::string& name);

// ---------------------------------------------------------------------------------------
// Writing

enum class OutputFormat {
  automatic, node, ele, neigh, edge, off, ply, ply_binary, obj, vtu, svg, geojson, txt, asc, png, face, mesh,
  poly  // Triangle's .poly: constrained triangulations only (write_cdt)
};

// The format a file name's extension implies; nullopt for an extension with no format.
std::optional<OutputFormat> output_format_for(std::string_view path);
// A format by name: node ele neigh edge off ply ply-binary obj vtu svg geojson txt asc png
// face mesh poly ("auto" is OutputFormat::automatic).
std::optional<OutputFormat> parse_output_format(std::string_view name);
std::string_view output_format_name(OutputFormat format);
// Every format, in the order the help texts list them.
std::span<const OutputFormat> output_formats();

// The format registry: what each writer writes, and which formats hold it. The writers, the
// command line and the bindings all ask it, so a format is accepted or refused in one place.
enum class Content {
  triangulation,              // write_triangulation (Delaunay2)
  tetrahedralization,         // write_tetrahedralization (off, ply, obj: the hull surface)
  cells,                      // write_cells (2D Voronoi cells)
  cells3,                     // write_cells3
  graph,                      // write_graph
  raster,                     // write_raster
  values,                     // write_interpolated
  constrained_triangulation,  // write_cdt
  surface,                    // write_alpha_shape in space, write_surface (a triangle mesh)
  values_list,                // write_alpha_spectrum, write_persistence (text)
};
// "triangulations", "tetrahedralizations", "Voronoi cells", ... (for messages).
std::string_view content_name(Content content);
// Whether files of `format` hold `content`.
bool holds(OutputFormat format, Content content);
// The formats that hold `content`, in output_formats() order.
std::vector<OutputFormat> formats_holding(Content content);
// The format to write `content` to `path` in: `chosen`, or for OutputFormat::automatic the
// path's extension. Throws OutputError "PATH: no output format for this extension (write one
// of .node .ele ...)" or "PATH: .svg does not hold tetrahedralizations (write one of ...)".
OutputFormat output_format(const std::string& path, OutputFormat chosen, Content content);

struct WriteOptions {
  OutputFormat format = OutputFormat::automatic;
  std::uint32_t first_index = 0;  // numbering of Triangle's files
  std::span<const double> z;      // empty, or one height per input point
};

// Writes a Delaunay3: TetGen's node ele neigh face (numbered from options.first_index; -1
// for no neighbour; .face lists the hull triangles, outward, with boundary marker 1), vtu
// (tetrahedra), mesh (medit: vertices, tetrahedra, the hull triangles), or the hull surface
// as off, ply, ply_binary, obj. Tetrahedra are listed as Delaunay3 gives them (orient3d > 0
// in Shewchuk's sign). For coplanar points (dimension 2) the planar triangles take the place
// of the hull triangles and there are no tetrahedra. Throws OutputError.
void write_tetrahedralization(const std::string& path, const Delaunay3& dt, const WriteOptions& options = {});
// The regular triangulation of weighted points, in the same formats: vertex ids are input
// indices, so hidden points appear as unused vertices, as merged duplicates do.
void write_tetrahedralization(const std::string& path, const Regular3& rt, const WriteOptions& options = {});

// Voronoi cells, one per input point (the layout of ClippedCells2 in voronoi2.hpp), as plain
// arrays so that the writers need nothing from the Voronoi code.
struct CellsView {
  std::span<const double> xy;              // vertices of all cells, x, y interleaved
  std::span<const std::uint32_t> offsets;  // cell i: vertices offsets[i] .. offsets[i+1]-1, counter-clockwise
  // Per input point, the point whose cell it shares (itself unless it is a merged
  // duplicate); empty when every point has its own cell.
  std::span<const std::uint32_t> representative;
  std::span<const double> sites;             // the input points, x, y interleaved
  std::optional<std::array<double, 4>> box;  // the clip window (xmin ymin xmax ymax), drawn in pictures
  std::span<const double> clip_polygon;      // or a clip polygon (x, y interleaved), drawn in pictures

  std::size_t size() const noexcept { return offsets.empty() ? 0 : offsets.size() - 1; }
  // Whether cell i is drawn and meshed: its own (not a duplicate's copy) and not empty.
  bool distinct(std::size_t i) const noexcept {
    return (representative.empty() || representative[i] == i) && offsets[i + 1] - offsets[i] >= 3;
  }
};
// Writes 3D Voronoi cells (voronoi3.hpp; `xyz` the input points): txt (one line per input
// point, `cell_format` expanded as format_cell does), off ply ply-binary obj (every face of
// every distinct non-empty cell as a polygon, property "site"), vtu (VTK polyhedra, type 42,
// cell data "site"). All but txt need the cells' geometry. `weights`: of power cells, for
// %r. Throws OutputError, InputError for a bad cell format.
void write_cells3(const std::string& path, const Voronoi3& cells, std::span<const double> xyz,
                  std::string_view cell_format, const WriteOptions& options = {},
                  std::span<const double> weights = {});
// Writes the finite triangles of `dt` (and for Triangle's .node all its input points) in the
// format of `options.format` or of the path's extension. Throws OutputError.
void write_triangulation(const std::string& path, const Delaunay2& dt, const WriteOptions& options = {});
void write_triangulation(const std::string& path, const Regular2& rt, const WriteOptions& options = {});
// Writes Voronoi cells: svg, geojson (one feature per input point, duplicates repeating the
// cell they share, empty cells as null geometries), off, ply, obj, vtu (one polygon per
// distinct non-empty cell, with its input index as property "site"). Triangle's formats hold triangulations only: OutputError.
void write_cells(const std::string& path, const CellsView& cells, const WriteOptions& options = {});

// Writes a graph over points (x, y interleaved): `edges` holds two vertex indices per edge.
// Formats: txt (one "a b" line per edge), edge (Triangle's .edge, numbered from
// options.first_index), obj (1-based lines), vtu (line cells), geojson (one LineString per
// edge, properties "a" and "b"), svg. options.z, if given, is the third coordinate of obj and
// vtu (a graph in space; the others show x and y). Throws OutputError, also for the other formats.
void write_graph(const std::string& path, std::span<const double> xy, std::span<const std::uint32_t> edges,
                 const std::string& title, const WriteOptions& options = {});

// Writes a triangle surface: xyz per vertex, three vertex indices per triangle, in a format
// holding Content::surface (off, ply, ply_binary, obj, vtu); `description` goes into the
// formats that carry comments. Throws OutputError.
void write_surface(const std::string& path, std::span<const double> xyz, std::span<const std::uint32_t> triangles,
                   const std::string& description, const WriteOptions& options = {});

// Writes reconstructed curves (reconstruct.hpp) as text: a comment line, then one curve
// per line, "closed" or "open" and its vertex numbers in order (from first_index). Throws
// OutputError.
void write_curves(const std::string& path, std::span<const Polyline> curves, std::uint32_t first_index = 0);

// A grid of values (an interpolated surface): ncols x nrows square cells of side `cell`,
// the lower left corner at (x, y); values row by row from the top (north) row, NaN where
// there is no value.
struct RasterView {
  std::size_t ncols = 0, nrows = 0;
  double x = 0.0, y = 0.0, cell = 1.0;
  std::span<const double> values;
};
// Writes a raster: asc (ESRI ASCII grid, NODATA_value -9999) or png (8-bit colour, a
// perceptual blue-to-yellow scale from the smallest to the largest value, transparent where
// NaN). Throws OutputError, also for other formats.
void write_raster(const std::string& path, const RasterView& raster, const WriteOptions& options = {});

// Interpolated values at query points (interpolate.hpp) as text: a comment line, then
// "x y value dx dy" per query ("nan" outside the hull). Throws OutputError.
void write_interpolated(const std::string& path, std::span<const double> queries,
                        std::span<const Interpolated> values);

// Writes a constrained triangulation's domain (cdt.triangles()): Triangle's node ele neigh
// edge poly (numbered from options.first_index; boundary markers as Triangle writes them: a
// vertex or edge on a segment gets its marker, one on the domain's boundary without one gets
// 1; .node carries the vertex attributes (Cdt2::vertex_attributes, interpolated for the
// Steiner points); .ele gets the regional attribute column with options.attributes; .poly lists the
// constrained edges, the holes and the regions; .edge every edge of the domain), vtu (cell
// data "region"), mesh (medit: vertices with their markers, the constrained edges, the
// triangles with their region), svg (the domain's edges, the constrained ones bolder), off ply
// ply-binary obj geojson. Every vertex is written (merged duplicates as unused ones), so ids
// equal input indices. Throws OutputError.
struct CdtWriteOptions {
  OutputFormat format = OutputFormat::automatic;
  std::uint32_t first_index = 0;
  bool markers = true;      // boundary markers in .node .edge .poly (Triangle's -B turns them off)
  bool attributes = false;  // the regional attribute column of .ele (Triangle's -A)
  std::span<const int> point_markers;  // empty, or the input vertices' own markers (kept when nonzero)
  std::string title;
};
void write_cdt(const std::string& path, const Cdt2& cdt, const CdtWriteOptions& options = {});

// A picture: any of a triangulation, cells, a graph, the sites.
struct SvgPicture {
  const Delaunay2* triangulation = nullptr;
  const CellsView* cells = nullptr;
  std::span<const double> graph_points;           // a graph: its points (x, y interleaved)
  std::span<const std::uint32_t> graph_edges;     // and two point indices per edge
  bool sites = true;
  std::string title;
  // Triangles over graph_points (three indices each), drawn thin under graph_edges, which
  // then stand out (the constrained edges of a CDT).
  std::span<const std::uint32_t> graph_triangles;
};
void write_svg(const std::string& path, const SvgPicture& picture);

// The boundary of an alpha shape (alpha.hpp) over the input points `points` (ambient
// dimension of `ac`). In space a triangle mesh: off, ply, ply-binary, obj, vtu (face
// property "regular": 1 for regular facets, 0 for singular ones). In the plane its edges as
// a graph (txt, edge, obj, vtu, geojson, svg). A manifold boundary (copies not empty) is
// written over its copies of the points. Throws OutputError.
void write_alpha_shape(const std::string& path, const AlphaComplex& ac, const AlphaBoundary& boundary,
                       std::span<const double> points, const WriteOptions& options = {});
// The union of balls per input point: "# id area volume" and a line per point (ids from
// first_index), then the totals as a comment.
void write_union_of_balls(const std::string& path, const UnionOfBalls& u, std::size_t first_index = 0);
// The spectrum, one value per line (txt), shortest round-trip decimals.
void write_alpha_spectrum(const std::string& path, std::span<const double> values);
// Persistence pairs, "dimension birth death" per line (death "inf" for an essential class).
void write_persistence(const std::string& path, std::span<const PersistencePair> pairs);

}  // namespace tessera
