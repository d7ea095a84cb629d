// Voronoi3 cells: one text line per input point from a voro++-style format (txt), every
// face of every distinct cell as a polygon soup (off, ply, obj; property "site"), or VTK
// polyhedra (vtu, cell type 42, with their faces).
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "tessera/io.hpp"
#include "tessera/voronoi3.hpp"
#include "writers.hpp"

namespace tessera {

void write_cells3(const std::string& path, const Voronoi3& cells, std::span<const double> xyz,
                  std::string_view cell_format, const WriteOptions& options, std::span<const double> weights) {
  const OutputFormat format = output_format(path, options.format, Content::cells3);
  const std::size_t n = cells.size();
  auto distinct = [&](std::size_t i) { return cells.representative()[i] == i && !cells.neighbors(i).empty(); };
  if (format == OutputFormat::txt) {
    check_cell_format(cell_format, cells.has_geometry(), !weights.empty());
    io_detail::AtomicFile out(path);
    for (std::size_t i = 0; i < n; ++i) out.text(format_cell(cells, xyz, i, cell_format, weights)).ch('\n');
    out.commit();
    return;
  }
  if (!cells.has_geometry()) throw OutputError(path + ": the cells were computed without their vertices and faces");
  if (format == OutputFormat::off || format == OutputFormat::ply || format == OutputFormat::ply_binary ||
      format == OutputFormat::obj) {
    std::vector<double> xy, z;
    io_detail::PolygonMesh mesh;
    mesh.offsets.push_back(0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!distinct(i)) continue;
      const Cell3 c = cells.cell(i);
      const auto base = static_cast<std::uint32_t>(z.size());
      for (std::size_t k = 0; k < c.vertex_count(); ++k) {
        xy.push_back(c.vertices[3 * k]);
        xy.push_back(c.vertices[3 * k + 1]);
        z.push_back(c.vertices[3 * k + 2]);
      }
      for (std::size_t f = 0; f < c.face_count(); ++f) {
        for (const std::uint32_t v : c.face(f)) mesh.indices.push_back(base + v);
        mesh.offsets.push_back(static_cast<std::uint32_t>(mesh.indices.size()));
        mesh.labels.push_back(static_cast<std::uint32_t>(i));
      }
    }
    mesh.xy = xy;
    mesh.z = z;
    mesh.label_name = "site";
    mesh.description = "tessera: 3D Voronoi cells, " + std::to_string(mesh.labels.size()) + " faces";
    io_detail::write_polygon_mesh(path, format, mesh);
    return;
  }
  // vtu: VTK polyhedra.
  std::size_t points = 0, polyhedra = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (distinct(i)) points += cells.cell(i).vertex_count(), ++polyhedra;
  io_detail::AtomicFile out(path);
  out.text("<?xml version=\"1.0\"?>\n<!-- tessera: 3D Voronoi cells -->\n"
           "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"")
      .integer(static_cast<std::int64_t>(points)).text("\" NumberOfCells=\"").integer(static_cast<std::int64_t>(polyhedra))
      .text("\">\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < n; ++i) {
    if (!distinct(i)) continue;
    const Cell3 c = cells.cell(i);
    for (std::size_t k = 0; k < c.vertex_count(); ++k)
      out.text("          ").real(c.vertices[3 * k]).ch(' ').real(c.vertices[3 * k + 1]).ch(' ').real(c.vertices[3 * k + 2]).ch('\n');
  }
  out.text("        </DataArray>\n      </Points>\n      <Cells>\n"
           "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  // Each polyhedron lists its own points, then (in "faces") its faces as counts and point ids.
  std::int64_t first = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!distinct(i)) continue;
    const std::size_t m = cells.cell(i).vertex_count();
    out.text("         ");
    for (std::size_t k = 0; k < m; ++k) out.ch(' ').integer(first + static_cast<std::int64_t>(k));
    out.ch('\n');
    first += static_cast<std::int64_t>(m);
  }
  out.text("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  first = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!distinct(i)) continue;
    first += static_cast<std::int64_t>(cells.cell(i).vertex_count());
    out.text("          ").integer(first).ch('\n');
  }
  // VTK cell type 42: polyhedron.
  out.text("        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  for (std::size_t k = 0; k < polyhedra; ++k) out.text("          42\n");
  out.text("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"faces\" format=\"ascii\">\n");
  std::vector<std::int64_t> face_offsets;
  std::int64_t written = 0;
  first = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!distinct(i)) continue;
    const Cell3 c = cells.cell(i);
    out.text("          ").integer(static_cast<std::int64_t>(c.face_count()));
    ++written;
    for (std::size_t f = 0; f < c.face_count(); ++f) {
      const auto loop = c.face(f);
      out.ch(' ').integer(static_cast<std::int64_t>(loop.size()));
      for (const std::uint32_t v : loop) out.ch(' ').integer(first + v);
      written += 1 + static_cast<std::int64_t>(loop.size());
    }
    out.ch('\n');
    face_offsets.push_back(written);
    first += static_cast<std::int64_t>(c.vertex_count());
  }
  out.text("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"faceoffsets\" format=\"ascii\">\n");
  for (const std::int64_t o : face_offsets) out.text("          ").integer(o).ch('\n');
  out.text("        </DataArray>\n      </Cells>\n      <CellData Scalars=\"site\">\n"
           "        <DataArray type=\"Int64\" Name=\"site\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < n; ++i)
    if (distinct(i)) out.text("          ").integer(static_cast<std::int64_t>(i)).ch('\n');
  out.text("        </DataArray>\n      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
  out.commit();
}

}  // namespace tessera
