// voro++-style custom output of Voronoi3 cells: a format string with % sequences, expanded
// per cell (the meanings of voro++'s documented "customized output" entries).
#include <charconv>
#include <cmath>
#include <string>

#include "tessera/error.hpp"
#include "tessera/voronoi3.hpp"

namespace tessera {
namespace {

// Shortest decimal text that reads back to the same double ("nan" for an empty cell's
// centroid).
void append_real(std::string& out, double x) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, r.ptr);
}

void append_integer(std::string& out, long long x) {
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, r.ptr);
}

bool is_geometry_entry(char c) {
  return c == 'w' || c == 'p' || c == 'P' || c == 'a' || c == 'f' || c == 't';
}

bool is_known_entry(char c) {
  static constexpr std::string_view kKnown = "ixyzqrvFcCwpPsnaft%";
  return kKnown.find(c) != std::string_view::npos;
}

// Area of face k of a cell, from its own vertices (relative to its first).
double face_area(const Cell3& cell, std::size_t k) {
  const auto f = cell.face(k);
  const double* o = &cell.vertices[3 * std::size_t{f[0]}];
  double nx = 0.0, ny = 0.0, nz = 0.0;
  for (std::size_t j = 1; j + 1 < f.size(); ++j) {
    const double* p = &cell.vertices[3 * std::size_t{f[j]}];
    const double* q = &cell.vertices[3 * std::size_t{f[j + 1]}];
    const double ux = p[0] - o[0], uy = p[1] - o[1], uz = p[2] - o[2];
    const double wx = q[0] - o[0], wy = q[1] - o[1], wz = q[2] - o[2];
    nx += uy * wz - uz * wy;
    ny += uz * wx - ux * wz;
    nz += ux * wy - uy * wx;
  }
  return 0.5 * std::sqrt(nx * nx + ny * ny + nz * nz);
}

}  // namespace

bool cell_format_needs_geometry(std::string_view format) {
  for (std::size_t k = 0; k + 1 < format.size(); ++k)
    if (format[k] == '%') {
      if (is_geometry_entry(format[k + 1])) return true;
      ++k;
    }
  return false;
}

void check_cell_format(std::string_view format, bool geometry, bool weighted) {
  for (std::size_t k = 0; k < format.size(); ++k) {
    if (format[k] != '%') continue;
    if (k + 1 == format.size()) throw InputError("cell format: a lone % at the end of \"" + std::string(format) + "\"");
    const char c = format[k + 1];
    if (!is_known_entry(c))
      throw InputError(std::string("cell format: unknown entry %") + c + " in \"" + std::string(format) + "\"");
    if (is_geometry_entry(c) && !geometry)
      throw InputError(std::string("cell format: %") + c + " needs the cells' vertices and faces (Voronoi3Options::geometry)");
    if (c == 'r' && !weighted) throw InputError("cell format: %r (the radius) needs weighted points (power cells)");
    ++k;
  }
}

std::string format_cell(const Voronoi3& cells, std::span<const double> xyz, std::size_t i, std::string_view format,
                        std::span<const double> weights) {
  check_cell_format(format, cells.has_geometry(), !weights.empty());
  std::string out;
  const double* site = &xyz[3 * i];
  const Cell3 cell = cells.has_geometry() ? cells.cell(i) : Cell3{};
  auto vertex_list = [&](bool relative) {
    for (std::size_t k = 0; k < cell.vertex_count(); ++k) {
      if (k > 0) out.push_back(' ');
      out.push_back('(');
      for (int a = 0; a < 3; ++a) {
        if (a > 0) out.push_back(',');
        append_real(out, cell.vertices[3 * k + a] - (relative ? site[a] : 0.0));
      }
      out.push_back(')');
    }
  };
  auto centroid = [&](bool relative) {
    const auto c = cells.centroid(i);
    for (int a = 0; a < 3; ++a) {
      if (a > 0) out.push_back(' ');
      append_real(out, c[a] - (relative ? site[a] : 0.0));
    }
  };
  for (std::size_t k = 0; k < format.size(); ++k) {
    if (format[k] != '%') {
      out.push_back(format[k]);
      continue;
    }
    switch (format[++k]) {
      case 'i': append_integer(out, static_cast<long long>(i)); break;
      case 'x': append_real(out, site[0]); break;
      case 'y': append_real(out, site[1]); break;
      case 'z': append_real(out, site[2]); break;
      case 'q':
        append_real(out, site[0]), out.push_back(' '), append_real(out, site[1]), out.push_back(' ');
        append_real(out, site[2]);
        break;
      case 'r': append_real(out, std::sqrt(weights[i])); break;  // NaN for a negative weight
      case 'v': append_real(out, cells.volume(i)); break;
      case 'F': append_real(out, cells.area(i)); break;
      case 'c': centroid(true); break;
      case 'C': centroid(false); break;
      case 'w': append_integer(out, static_cast<long long>(cell.vertex_count())); break;
      case 'p': vertex_list(true); break;
      case 'P': vertex_list(false); break;
      case 's': append_integer(out, static_cast<long long>(cells.neighbors(i).size())); break;
      case 'n': {
        const auto nb = cells.neighbors(i);
        for (std::size_t f = 0; f < nb.size(); ++f) {
          if (f > 0) out.push_back(' ');
          append_integer(out, nb[f]);
        }
        break;
      }
      case 'a':
        for (std::size_t f = 0; f < cell.face_count(); ++f) {
          if (f > 0) out.push_back(' ');
          append_integer(out, static_cast<long long>(cell.face(f).size()));
        }
        break;
      case 'f':
        for (std::size_t f = 0; f < cell.face_count(); ++f) {
          if (f > 0) out.push_back(' ');
          append_real(out, face_area(cell, f));
        }
        break;
      case 't':
        for (std::size_t f = 0; f < cell.face_count(); ++f) {
          if (f > 0) out.push_back(' ');
          out.push_back('(');
          const auto loop = cell.face(f);
          for (std::size_t j = 0; j < loop.size(); ++j) {
            if (j > 0) out.push_back(',');
            append_integer(out, loop[j]);
          }
          out.push_back(')');
        }
        break;
      default: out.push_back('%'); break;  // "%%"
    }
  }
  return out;
}

}  // namespace tessera
