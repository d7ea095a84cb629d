// Tetrahedralizations (Delaunay3): TetGen's files, VTK, medit, and the hull as a surface.
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "tessera/delaunay3.hpp"
#include "tessera/regular3.hpp"
#include "tessera/io.hpp"
#include "writers.hpp"

namespace tessera {

void write_tetrahedralization(const std::string& path, const Delaunay3& dt, const WriteOptions& options) {
  const OutputFormat format = output_format(path, options.format, Content::tetrahedralization);
  const std::int64_t base = options.first_index;
  const std::size_t n = dt.input_size();
  const auto xyz = dt.points();
  const std::vector<std::uint32_t> tets = dt.tetrahedra();
  // The boundary: hull triangles in 3D, the planar triangles of coplanar points.
  const std::vector<std::uint32_t> faces = dt.dimension() == 3 ? dt.hull() : dt.triangles();
  auto number = [&](std::uint32_t v) { return v == kNone ? std::int64_t{-1} : std::int64_t{v} + base; };
  switch (format) {
    case OutputFormat::node:
    case OutputFormat::ele:
    case OutputFormat::neigh:
    case OutputFormat::face: {
      io_detail::AtomicFile out(path);
      if (format == OutputFormat::node) {
        out.integer(static_cast<std::int64_t>(n)).text(" 3 0 0\n");
        for (std::size_t i = 0; i < n; ++i)
          out.integer(static_cast<std::int64_t>(i) + base).ch(' ').real(xyz[3 * i]).ch(' ').real(xyz[3 * i + 1])
              .ch(' ').real(xyz[3 * i + 2]).ch('\n');
      } else if (format == OutputFormat::face) {
        out.integer(static_cast<std::int64_t>(faces.size() / 3)).text(" 1\n");
        for (std::size_t f = 0; f < faces.size() / 3; ++f)
          out.integer(static_cast<std::int64_t>(f) + base).ch(' ').integer(number(faces[3 * f])).ch(' ')
              .integer(number(faces[3 * f + 1])).ch(' ').integer(number(faces[3 * f + 2])).text(" 1\n");
      } else {
        const std::vector<std::uint32_t> values = format == OutputFormat::ele ? tets : dt.neighbors();
        out.integer(static_cast<std::int64_t>(values.size() / 4)).text(format == OutputFormat::ele ? " 4 0\n" : " 4\n");
        for (std::size_t t = 0; t < values.size() / 4; ++t) {
          out.integer(static_cast<std::int64_t>(t) + base);
          for (std::size_t i = 0; i < 4; ++i) out.ch(' ').integer(number(values[4 * t + i]));
          out.ch('\n');
        }
      }
      out.commit();
      return;
    }
    case OutputFormat::mesh: {
      // medit: 1-based; the last number of each element is a reference (here 0 or 1).
      io_detail::AtomicFile out(path);
      out.text("MeshVersionFormatted 2\nDimension 3\nVertices\n").integer(static_cast<std::int64_t>(n)).ch('\n');
      for (std::size_t i = 0; i < n; ++i)
        out.real(xyz[3 * i]).ch(' ').real(xyz[3 * i + 1]).ch(' ').real(xyz[3 * i + 2]).text(" 0\n");
      out.text("Triangles\n").integer(static_cast<std::int64_t>(faces.size() / 3)).ch('\n');
      for (std::size_t f = 0; f < faces.size() / 3; ++f)
        out.integer(std::int64_t{faces[3 * f]} + 1).ch(' ').integer(std::int64_t{faces[3 * f + 1]} + 1).ch(' ')
            .integer(std::int64_t{faces[3 * f + 2]} + 1).text(" 1\n");
      out.text("Tetrahedra\n").integer(static_cast<std::int64_t>(tets.size() / 4)).ch('\n');
      for (std::size_t t = 0; t < tets.size() / 4; ++t) {
        for (std::size_t i = 0; i < 4; ++i) out.integer(std::int64_t{tets[4 * t + i]} + 1).ch(' ');
        out.text("0\n");
      }
      out.text("End\n");
      out.commit();
      return;
    }
    case OutputFormat::vtu: {
      io_detail::AtomicFile out(path);
      const std::size_t m = tets.empty() ? faces.size() / 3 : tets.size() / 4;
      const std::size_t corners = tets.empty() ? 3 : 4;
      const auto& cells = tets.empty() ? faces : tets;
      out.text("<?xml version=\"1.0\"?>\n<!-- tessera: Delaunay tetrahedralization, ").integer(static_cast<std::int64_t>(n))
          .text(" input points -->\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"")
          .integer(static_cast<std::int64_t>(n)).text("\" NumberOfCells=\"").integer(static_cast<std::int64_t>(m))
          .text("\">\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
      for (std::size_t i = 0; i < n; ++i)
        out.text("          ").real(xyz[3 * i]).ch(' ').real(xyz[3 * i + 1]).ch(' ').real(xyz[3 * i + 2]).ch('\n');
      out.text("        </DataArray>\n      </Points>\n      <Cells>\n"
               "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
      for (std::size_t t = 0; t < m; ++t) {
        out.text("         ");
        for (std::size_t i = 0; i < corners; ++i) out.ch(' ').integer(cells[corners * t + i]);
        out.ch('\n');
      }
      out.text("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
      for (std::size_t t = 0; t < m; ++t) out.text("          ").integer(static_cast<std::int64_t>(corners * (t + 1))).ch('\n');
      // VTK cell types: 10 tetrahedron, 5 triangle.
      out.text("        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
      for (std::size_t t = 0; t < m; ++t) out.text(corners == 4 ? "          10\n" : "          5\n");
      out.text("        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
      out.commit();
      return;
    }
    case OutputFormat::off:
    case OutputFormat::ply:
    case OutputFormat::ply_binary:
    case OutputFormat::obj: {
      // The hull surface over all the points (ids = input indices).
      WriteOptions surface;
      surface.format = format;
      return write_surface(path, xyz, faces,
                           "tessera: convex hull of " + std::to_string(n) + " points, " +
                               std::to_string(faces.size() / 3) + " triangles",
                           surface);
    }
    default: break;  // output_format refused the others
  }
}

void write_tetrahedralization(const std::string& path, const Regular3& rt, const WriteOptions& options) {
  write_tetrahedralization(path, detail::engine_of(rt), options);
}

}  // namespace tessera
