// Triangulations and cells as meshes: Triangle's .node/.ele/.neigh/.edge (as Triangle's
// documentation describes them), OFF, PLY (ascii and binary little-endian), OBJ and VTK's
// XML UnstructuredGrid.
#include <algorithm>
#include <bit>
#include <cctype>
#include <cstring>

#include "atomic_file.hpp"
#include "tessera/delaunay2.hpp"
#include "tessera/regular2.hpp"
#include "writers.hpp"

namespace tessera {
namespace {

using io_detail::AtomicFile;
using io_detail::PolygonMesh;

// Endpoints of every edge once, with whether it is on the hull: across a hull edge there is
// no finite neighbour, and an interior edge is listed by the lower-numbered of its triangles.
struct Edge {
  std::uint32_t a, b;
  bool boundary;
};
std::vector<Edge> edges_of(const Delaunay2& dt) {
  std::vector<Edge> edges;
  if (dt.dimension() < 2) {
    const auto chain = dt.hull();
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) edges.push_back({chain[k], chain[k + 1], true});
    return edges;
  }
  const auto tri = dt.triangles();
  const auto nb = dt.neighbors();
  edges.reserve(tri.size());
  for (std::size_t t = 0; t < tri.size() / 3; ++t)
    for (std::size_t i = 0; i < 3; ++i) {
      const std::uint32_t u = nb[3 * t + i];
      if (u == kNone || t < u) edges.push_back({tri[3 * t + (i + 1) % 3], tri[3 * t + (i + 2) % 3], u == kNone});
    }
  return edges;
}

void write_triangle_file(const std::string& path, OutputFormat format, const Delaunay2& dt, const WriteOptions& options) {
  const std::int64_t base = options.first_index;
  AtomicFile out(path);
  if (format == OutputFormat::node) {
    const std::size_t n = dt.input_size();
    const auto xy = dt.points();
    std::vector<std::uint8_t> on_hull(n, 0);
    for (std::uint32_t v : dt.hull()) on_hull[v] = 1;
    out.integer(static_cast<std::int64_t>(n)).text(" 2 ").integer(options.z.empty() ? 0 : 1).text(" 1\n");
    for (std::size_t i = 0; i < n; ++i) {
      out.integer(static_cast<std::int64_t>(i) + base).ch(' ').real(xy[2 * i]).ch(' ').real(xy[2 * i + 1]);
      if (!options.z.empty()) out.ch(' ').real(options.z[i]);
      out.text(on_hull[i] ? " 1\n" : " 0\n");
    }
  } else if (format == OutputFormat::ele || format == OutputFormat::neigh) {
    const auto values = format == OutputFormat::ele ? dt.triangles() : dt.neighbors();
    const std::size_t count = values.size() / 3;
    out.integer(static_cast<std::int64_t>(count)).text(format == OutputFormat::ele ? " 3 0\n" : " 3\n");
    for (std::size_t t = 0; t < count; ++t) {
      out.integer(static_cast<std::int64_t>(t) + base);
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t v = values[3 * t + i];
        // Triangle writes -1 for "no neighbour" whatever the numbering base.
        out.ch(' ').integer(v == kNone ? -1 : static_cast<std::int64_t>(v) + base);
      }
      out.ch('\n');
    }
  } else {
    const auto edges = edges_of(dt);
    out.integer(static_cast<std::int64_t>(edges.size())).text(" 1\n");
    for (std::size_t e = 0; e < edges.size(); ++e)
      out.integer(static_cast<std::int64_t>(e) + base).ch(' ').integer(edges[e].a + base).ch(' ')
          .integer(edges[e].b + base).text(edges[e].boundary ? " 1\n" : " 0\n");
  }
  out.commit();
}

template <class T>
void put_little_endian(AtomicFile& out, T value) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(bytes, bytes + sizeof(T));
  out.bytes(bytes, sizeof(T));
}

}  // namespace

namespace io_detail {

void write_polygon_mesh(const std::string& path, OutputFormat format, const PolygonMesh& mesh) {
  const std::size_t nv = mesh.xy.size() / 2;
  const std::size_t nf = mesh.offsets.empty() ? 0 : mesh.offsets.size() - 1;
  auto z = [&](std::size_t v) { return mesh.z.empty() ? 0.0 : mesh.z[v]; };
  auto face_size = [&](std::size_t f) { return mesh.offsets[f + 1] - mesh.offsets[f]; };
  auto label = [&](std::size_t f) { return mesh.labels[f] == kNone ? std::int64_t{-1} : std::int64_t{mesh.labels[f]}; };
  AtomicFile out(path);
  switch (format) {
    case OutputFormat::off:
      out.text("OFF\n").integer(static_cast<std::int64_t>(nv)).ch(' ').integer(static_cast<std::int64_t>(nf)).text(" 0\n");
      for (std::size_t v = 0; v < nv; ++v) out.real(mesh.xy[2 * v]).ch(' ').real(mesh.xy[2 * v + 1]).ch(' ').real(z(v)).ch('\n');
      for (std::size_t f = 0; f < nf; ++f) {
        out.integer(face_size(f));
        for (std::uint32_t k = mesh.offsets[f]; k < mesh.offsets[f + 1]; ++k) out.ch(' ').integer(mesh.indices[k]);
        out.ch('\n');
      }
      break;
    case OutputFormat::obj:
      out.text("# ").text(mesh.description).text("\n");
      for (std::size_t v = 0; v < nv; ++v)
        out.text("v ").real(mesh.xy[2 * v]).ch(' ').real(mesh.xy[2 * v + 1]).ch(' ').real(z(v)).ch('\n');
      for (std::size_t f = 0; f < nf; ++f) {
        out.ch('f');
        for (std::uint32_t k = mesh.offsets[f]; k < mesh.offsets[f + 1]; ++k) out.ch(' ').integer(std::int64_t{mesh.indices[k]} + 1);
        out.ch('\n');
      }
      break;
    case OutputFormat::ply:
    case OutputFormat::ply_binary: {
      const bool binary = format == OutputFormat::ply_binary;
      std::uint32_t largest = 0;
      for (std::size_t f = 0; f < nf; ++f) largest = std::max(largest, face_size(f));
      // The count type of the face list must hold the largest polygon.
      const bool wide = largest > 255;
      out.text("ply\nformat ").text(binary ? "binary_little_endian" : "ascii").text(" 1.0\ncomment ")
          .text(mesh.description).text("\nelement vertex ").integer(static_cast<std::int64_t>(nv))
          .text("\nproperty double x\nproperty double y\nproperty double z\nelement face ").integer(static_cast<std::int64_t>(nf))
          .text(wide ? "\nproperty list uint int vertex_indices\n" : "\nproperty list uchar int vertex_indices\n");
      if (!mesh.labels.empty()) out.text("property int ").text(mesh.label_name).ch('\n');
      out.text("end_header\n");
      for (std::size_t v = 0; v < nv; ++v) {
        if (binary) {
          put_little_endian(out, mesh.xy[2 * v]);
          put_little_endian(out, mesh.xy[2 * v + 1]);
          put_little_endian(out, z(v));
        } else {
          out.real(mesh.xy[2 * v]).ch(' ').real(mesh.xy[2 * v + 1]).ch(' ').real(z(v)).ch('\n');
        }
      }
      for (std::size_t f = 0; f < nf; ++f) {
        if (binary) {
          if (wide) put_little_endian(out, face_size(f));
          else put_little_endian(out, static_cast<std::uint8_t>(face_size(f)));
          for (std::uint32_t k = mesh.offsets[f]; k < mesh.offsets[f + 1]; ++k)
            put_little_endian(out, static_cast<std::int32_t>(mesh.indices[k]));
          if (!mesh.labels.empty()) put_little_endian(out, static_cast<std::int32_t>(label(f)));
        } else {
          out.integer(face_size(f));
          for (std::uint32_t k = mesh.offsets[f]; k < mesh.offsets[f + 1]; ++k) out.ch(' ').integer(mesh.indices[k]);
          if (!mesh.labels.empty()) out.ch(' ').integer(label(f));
          out.ch('\n');
        }
      }
      break;
    }
    case OutputFormat::vtu: {
      out.text("<?xml version=\"1.0\"?>\n<!-- ").text(mesh.description)
          .text(" -->\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"")
          .integer(static_cast<std::int64_t>(nv)).text("\" NumberOfCells=\"").integer(static_cast<std::int64_t>(nf))
          .text("\">\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
      for (std::size_t v = 0; v < nv; ++v)
        out.text("          ").real(mesh.xy[2 * v]).ch(' ').real(mesh.xy[2 * v + 1]).ch(' ').real(z(v)).ch('\n');
      out.text("        </DataArray>\n      </Points>\n      <Cells>\n"
               "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
      for (std::size_t f = 0; f < nf; ++f) {
        out.text("         ");
        for (std::uint32_t k = mesh.offsets[f]; k < mesh.offsets[f + 1]; ++k) out.ch(' ').integer(mesh.indices[k]);
        out.ch('\n');
      }
      out.text("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
      for (std::size_t f = 0; f < nf; ++f) out.text("          ").integer(mesh.offsets[f + 1]).ch('\n');
      // VTK cell types: 5 triangle, 7 polygon.
      out.text("        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
      for (std::size_t f = 0; f < nf; ++f) out.text(face_size(f) == 3 ? "          5\n" : "          7\n");
      out.text("        </DataArray>\n      </Cells>\n");
      if (!mesh.labels.empty()) {
        out.text("      <CellData Scalars=\"").text(mesh.label_name).text("\">\n        <DataArray type=\"Int64\" Name=\"")
            .text(mesh.label_name).text("\" format=\"ascii\">\n");
        for (std::size_t f = 0; f < nf; ++f) out.text("          ").integer(label(f)).ch('\n');
        out.text("        </DataArray>\n      </CellData>\n");
      }
      out.text("    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
      break;
    }
    default: throw OutputError(path + ": ." + std::string(output_format_name(format)) + " is not a polygon mesh format");
  }
  out.commit();
}

}  // namespace io_detail

void write_triangulation(const std::string& path, const Delaunay2& dt, const WriteOptions& options) {
  const OutputFormat format = output_format(path, options.format, Content::triangulation);
  if (!options.z.empty() && options.z.size() != dt.input_size())
    throw OutputError(path + ": WriteOptions::z needs one height per input point");
  switch (format) {
    case OutputFormat::node:
    case OutputFormat::ele:
    case OutputFormat::neigh:
    case OutputFormat::edge: return write_triangle_file(path, format, dt, options);
    case OutputFormat::svg: {
      SvgPicture picture;
      picture.triangulation = &dt;
      picture.title = "Delaunay triangulation of " + std::to_string(dt.input_size()) + " points";
      return write_svg(path, picture);
    }
    case OutputFormat::geojson: {
      const auto tri = dt.triangles();
      const auto xy = dt.points();
      return io_detail::write_polygon_features(path, tri.size() / 3, "triangle", [&](std::size_t t, std::vector<double>& ring) {
        for (std::size_t i = 0; i < 3; ++i) {
          ring.push_back(xy[2 * tri[3 * t + i]]);
          ring.push_back(xy[2 * tri[3 * t + i] + 1]);
        }
      });
    }
    default: {
      PolygonMesh mesh;
      mesh.xy = dt.points();
      mesh.z = options.z;
      mesh.indices = dt.triangles();
      mesh.offsets.resize(mesh.indices.size() / 3 + 1);
      for (std::size_t f = 0; f < mesh.offsets.size(); ++f) mesh.offsets[f] = static_cast<std::uint32_t>(3 * f);
      mesh.description = "tessera: Delaunay triangulation, " + std::to_string(dt.input_size()) + " input points, " +
                         std::to_string(dt.triangle_count()) + " triangles";
      return io_detail::write_polygon_mesh(path, format, mesh);
    }
  }
}

void write_cells(const std::string& path, const CellsView& cells, const WriteOptions& options) {
  const OutputFormat format = output_format(path, options.format, Content::cells);
  const std::size_t cell_count = cells.size();
  switch (format) {
    case OutputFormat::svg: {
      SvgPicture picture;
      picture.cells = &cells;
      picture.title = "Voronoi cells of " + std::to_string(cells.sites.size() / 2) + " points";
      return write_svg(path, picture);
    }
    case OutputFormat::geojson:
      // One feature per input point, as GIS joins expect: merged duplicates repeat their cell.
      return io_detail::write_polygon_features(path, cell_count, "site", [&](std::size_t i, std::vector<double>& ring) {
        ring.assign(cells.xy.begin() + 2 * std::ptrdiff_t{cells.offsets[i]}, cells.xy.begin() + 2 * std::ptrdiff_t{cells.offsets[i + 1]});
      });
    default: {
      PolygonMesh mesh;
      mesh.xy = cells.xy;
      mesh.label_name = "site";
      mesh.offsets.push_back(0);
      for (std::size_t c = 0; c < cell_count; ++c) {
        if (!cells.distinct(c)) continue;
        for (std::uint32_t k = cells.offsets[c]; k < cells.offsets[c + 1]; ++k) mesh.indices.push_back(k);
        mesh.offsets.push_back(static_cast<std::uint32_t>(mesh.indices.size()));
        mesh.labels.push_back(static_cast<std::uint32_t>(c));
      }
      mesh.description = "tessera: Voronoi cells, " + std::to_string(mesh.labels.size()) + " cells";
      return io_detail::write_polygon_mesh(path, format, mesh);
    }
  }
}

void write_triangulation(const std::string& path, const Regular2& rt, const WriteOptions& options) {
  write_triangulation(path, detail::engine_of(rt), options);
}

}  // namespace tessera
