// Graphs over points (the proximity graphs of `tessera graph`): edge lists in the formats
// that carry lines.
#include "atomic_file.hpp"
#include "tessera/io.hpp"
#include "tessera/reconstruct.hpp"

namespace tessera {

void write_graph(const std::string& path, std::span<const double> xy, std::span<const std::uint32_t> edges,
                 const std::string& title, const WriteOptions& options) {
  const OutputFormat format = output_format(path, options.format, Content::graph);
  for (const std::uint32_t v : edges)
    if (v >= xy.size() / 2)
      throw OutputError(path + ": edge endpoint " + std::to_string(v) + " is not one of the " +
                        std::to_string(xy.size() / 2) + " points");
  if (format == OutputFormat::svg) {
    SvgPicture picture;
    picture.graph_points = xy;
    picture.graph_edges = edges;
    picture.title = title;
    return write_svg(path, picture);
  }
  const std::size_t n = xy.size() / 2, m = edges.size() / 2;
  if (!options.z.empty() && options.z.size() != n) throw OutputError(path + ": WriteOptions::z needs one value per point");
  auto z = [&](std::size_t v) { return options.z.empty() ? 0.0 : options.z[v]; };
  auto a = [&](std::size_t k) { return std::int64_t{edges[2 * k]}; };
  auto b = [&](std::size_t k) { return std::int64_t{edges[2 * k + 1]}; };
  io_detail::AtomicFile out(path);
  switch (format) {
    case OutputFormat::txt:
      out.text("# ").text(title).text(": ").integer(static_cast<std::int64_t>(m)).text(" edges, a b per line\n");
      for (std::size_t k = 0; k < m; ++k) out.integer(a(k)).ch(' ').integer(b(k)).ch('\n');
      break;
    case OutputFormat::edge: {
      // Triangle's .edge: "count markers", then "number a b"; no boundary markers here.
      const std::int64_t base = options.first_index;
      out.integer(static_cast<std::int64_t>(m)).text(" 0\n");
      for (std::size_t k = 0; k < m; ++k)
        out.integer(static_cast<std::int64_t>(k) + base).ch(' ').integer(a(k) + base).ch(' ').integer(b(k) + base).ch('\n');
      out.text("# ").text(title).ch('\n');
      break;
    }
    case OutputFormat::obj:
      out.text("# ").text(title).ch('\n');
      for (std::size_t v = 0; v < n; ++v) out.text("v ").real(xy[2 * v]).ch(' ').real(xy[2 * v + 1]).ch(' ').real(z(v)).ch('\n');
      for (std::size_t k = 0; k < m; ++k) out.text("l ").integer(a(k) + 1).ch(' ').integer(b(k) + 1).ch('\n');
      break;
    case OutputFormat::vtu:
      out.text("<?xml version=\"1.0\"?>\n<!-- ").text(title)
          .text(" -->\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"")
          .integer(static_cast<std::int64_t>(n)).text("\" NumberOfCells=\"").integer(static_cast<std::int64_t>(m))
          .text("\">\n      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
      for (std::size_t v = 0; v < n; ++v) out.text("          ").real(xy[2 * v]).ch(' ').real(xy[2 * v + 1]).ch(' ').real(z(v)).ch('\n');
      out.text("        </DataArray>\n      </Points>\n      <Cells>\n"
               "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
      for (std::size_t k = 0; k < m; ++k) out.text("          ").integer(a(k)).ch(' ').integer(b(k)).ch('\n');
      out.text("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
      for (std::size_t k = 0; k < m; ++k) out.text("          ").integer(2 * static_cast<std::int64_t>(k) + 2).ch('\n');
      // VTK cell type 3: a line.
      out.text("        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
      for (std::size_t k = 0; k < m; ++k) out.text("          3\n");
      out.text("        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
      break;
    default:  // geojson
      out.text("{\"type\":\"FeatureCollection\",\"features\":[");
      for (std::size_t k = 0; k < m; ++k) {
        out.text(k ? ",\n" : "\n").text("{\"type\":\"Feature\",\"properties\":{\"a\":").integer(a(k)).text(",\"b\":")
            .integer(b(k)).text("},\"geometry\":{\"type\":\"LineString\",\"coordinates\":[[")
            .real(xy[2 * std::size_t(a(k))]).ch(',').real(xy[2 * std::size_t(a(k)) + 1]).text("],[")
            .real(xy[2 * std::size_t(b(k))]).ch(',').real(xy[2 * std::size_t(b(k)) + 1]).text("]]}}");
      }
      out.text("\n]}\n");
      break;
  }
  out.commit();
}

void write_curves(const std::string& path, std::span<const Polyline> curves, std::uint32_t first_index) {
  io_detail::AtomicFile out(path);
  out.text("# ").integer(static_cast<std::int64_t>(curves.size()))
      .text(" curves: \"closed\" or \"open\", then the point numbers in order\n");
  for (const Polyline& c : curves) {
    out.text(c.closed ? "closed" : "open");
    for (const std::uint32_t v : c.vertices) out.ch(' ').integer(std::int64_t{v} + first_index);
    out.ch('\n');
  }
  out.commit();
}

}  // namespace tessera
