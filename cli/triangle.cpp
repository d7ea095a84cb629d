// tessera triangle -SWITCHES FILE : Triangle's command line, for a drop-in swap of binaries.
// Reads FILE.poly (-p) or FILE.node, writes FILE.1.node, FILE.1.ele, FILE.1.poly (-p, -c),
// FILE.1.edge (-e), FILE.1.neigh (-n), as Triangle names and formats them.
//
// Switches (Triangle's meaning): p q[angle] a[area] (a number: global; without: the .poly's
// regional limits; both may be given) A c D e n z Q V S[count] B P N E O Y (no Steiner points
// on boundary segments; YY: on any segment). Every other Triangle switch is refused by name
// rather than ignored.
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "pslg.hpp"

namespace tessera::cli {
namespace {

struct Switches {
  bool p = false, q = false, fixed_area = false, regional_area = false, A = false, c = false, D = false, e = false,
       n = false, z = false, Q = false, V = false, B = false, P = false, N = false, E = false, O = false;
  double angle = 20.0, area = -1.0;
  std::size_t steiner = 0;
  bool steiner_set = false;
  int Y = 0;  // how many times -Y was given
};

const char* triangle_meaning(char c) {
  switch (c) {
    case 'r': return "refine a previous triangulation";
    case 'u': return "a user-defined triangle constraint";
    case 'v': return "write the Voronoi diagram";
    case 'g': return "write an OFF file";
    case 'j': return "jettison unused vertices";
    case 'o': return "second-order (6-node) triangles";
    case 'I': return "no iteration numbers";
    case 'X': return "no exact arithmetic";
    case 'i': return "incremental algorithm";
    case 'F': return "Fortune's sweepline algorithm";
    case 'l': return "vertical cuts only";
    case 's': return "force segments by splitting";
    case 'C': return "consistency check";
    case 'L': return "alias of -s";
    case 'k': return "k-th order";
    default: return nullptr;
  }
}

// Triangle's numbers: digits and '.' right after the switch letter.
std::string number_after(const std::string& s, std::size_t& j) {
  std::string digits;
  while (j + 1 < s.size() && ((s[j + 1] >= '0' && s[j + 1] <= '9') || s[j + 1] == '.')) digits += s[++j];
  return digits;
}

double parse_real(const std::string& digits, char letter) {
  char* end = nullptr;
  const double v = std::strtod(digits.c_str(), &end);
  if (digits.empty() || end != digits.c_str() + digits.size())
    throw UsageError(std::string("-") + letter + ": '" + digits + "' is not a number");
  return v;
}

Switches parse_switches(const std::vector<std::string>& args) {
  Switches sw;
  for (const std::string& arg : args)
    for (std::size_t j = 1; j < arg.size(); ++j) {
      const char c = arg[j];
      switch (c) {
        case 'p': sw.p = true; break;
        case 'q': {
          sw.q = true;
          const std::string d = number_after(arg, j);
          if (!d.empty()) sw.angle = parse_real(d, c);
          break;
        }
        case 'a': {
          const std::string d = number_after(arg, j);
          if (d.empty()) {
            sw.regional_area = true;
          } else {
            sw.fixed_area = true;
            sw.area = parse_real(d, c);
            if (!(sw.area > 0)) throw UsageError("-a" + d + ": the area limit must be positive");
          }
          break;
        }
        case 'S': {
          const std::string d = number_after(arg, j);
          sw.steiner_set = true;
          sw.steiner = d.empty() ? 0 : static_cast<std::size_t>(parse_real(d, c));
          break;
        }
        case 'A': sw.A = true; break;
        case 'c': sw.c = true; break;
        case 'D': sw.D = true; break;
        case 'e': sw.e = true; break;
        case 'n': sw.n = true; break;
        case 'z': sw.z = true; break;
        case 'Q': sw.Q = true; break;
        case 'V': sw.V = true; break;
        case 'B': sw.B = true; break;
        case 'P': sw.P = true; break;
        case 'N': sw.N = true; break;
        case 'E': sw.E = true; break;
        case 'O': sw.O = true; break;
        case 'Y':
          if (++sw.Y > 2) throw UsageError("-Y at most twice (-YY: no Steiner points on any segment)");
          break;
        default:
          if (const char* what = triangle_meaning(c))
            throw UsageError(std::string("Triangle's switch -") + c + " (" + what + ") is not implemented");
          throw UsageError(std::string("unknown switch -") + c + " in '" + arg + "'");
      }
    }
  if (sw.q && !(sw.angle >= 0 && sw.angle <= 60)) throw UsageError("-q: the angle must be at most 60 degrees");
  return sw;
}

// Triangle's file names: the extension .node .poly .ele is dropped from FILE.
std::string stem_of(const std::string& file) {
  for (const char* ext : {".node", ".poly", ".ele"}) {
    const std::string e = ext;
    if (file.size() > e.size() && file.compare(file.size() - e.size(), e.size(), e) == 0) return file.substr(0, file.size() - e.size());
  }
  return file;
}

struct TriangleArgs {
  std::vector<std::string> raw;
  bool help = false;
};

int run_triangle(const TriangleArgs& a) {
  std::vector<std::string> switches;
  std::string file;
  for (const std::string& arg : a.raw) {
    if (arg.size() > 1 && arg[0] == '-') switches.push_back(arg);
    else if (file.empty()) file = arg;
    else throw UsageError("one input file, found '" + file + "' and '" + arg + "'");
  }
  if (file.empty()) throw UsageError("no input file (tessera triangle -SWITCHES FILE.poly|FILE.node)");
  const Switches sw = parse_switches(switches);
  const std::string stem = stem_of(file);
  // Triangle reads the .poly only with -p; otherwise the .node of the same name.
  const std::string input = stem + (sw.p ? ".poly" : ".node");
  if (!sw.Q) std::printf("Opening %s.\n", input.c_str());
  Pslg pslg = sw.p ? read_pslg(input) : [&] {
    // Without -p the vertices alone, even with an .edge file beside them.
    Pslg points = read_pslg(input);
    points.segments.clear();
    points.segment_markers.clear();
    return points;
  }();
  const DomainRule rule = sw.c || !sw.p || pslg.segments.empty() ? DomainRule::hull : DomainRule::enclosed;
  const bool use_regions = sw.A || sw.regional_area;
  const Stopwatch clock;
  Cdt2 cdt = build_cdt(pslg, rule, true, !sw.O, use_regions, sw.regional_area);
  const bool quality = sw.q || sw.fixed_area || sw.regional_area;
  MeshReport report;
  if (quality || sw.D) {
    MeshOptions mesh;
    mesh.min_angle = sw.q ? sw.angle : 0.0;
    mesh.max_area = sw.fixed_area ? sw.area : -1.0;
    if (sw.steiner_set) mesh.max_steiner = sw.steiner;
    mesh.segment_splits = sw.Y == 0   ? MeshOptions::SegmentSplits::all
                          : sw.Y == 1 ? MeshOptions::SegmentSplits::interior_only
                                      : MeshOptions::SegmentSplits::none;
    report = sw.D ? refine_conforming(cdt, mesh) : refine(cdt, mesh);  // -D alone: conforming only
  } else {
    report.quality = mesh_quality(cdt);
  }
  const double ms = clock.ms();

  const std::string out = stem + ".1.";
  std::vector<std::string> paths;
  std::vector<OutputFormat> formats;
  auto want = [&](bool yes, const char* ext, OutputFormat f) {
    if (!yes) return;
    paths.push_back(out + ext);
    formats.push_back(f);
  };
  want(!sw.N, "node", OutputFormat::node);
  want(!sw.E, "ele", OutputFormat::ele);
  want((sw.p || sw.c) && !sw.P, "poly", OutputFormat::poly);
  want(sw.e, "edge", OutputFormat::edge);
  want(sw.n, "neigh", OutputFormat::neigh);
  CdtWriteOptions options;
  // Triangle numbers as the input's first vertex does (-z: from 0 where the input does not say).
  options.first_index = pslg.first_index;
  if (sw.z) options.first_index = 0;
  options.markers = !sw.B;
  options.attributes = sw.A && !pslg.regions.empty();
  for (std::size_t k = 0; k < paths.size(); ++k) {
    if (!sw.Q) std::printf("Writing %s.\n", paths[k].c_str());
  }
  write_cdt_outputs(paths, formats, cdt, pslg, options);
  if (!sw.Q) {
    std::printf("\nOutput vertices: %zu\nOutput triangles: %zu\nOutput edges: %zu\nOutput boundary edges: %zu\n",
                cdt.point_count(), cdt.triangle_count(), (3 * cdt.triangle_count() + cdt.constrained_edges().size() / 2) / 2,
                cdt.constrained_edges().size() / 2);
    if (quality) std::printf("Steiner points: %zu\n", report.steiner_points);
  }
  if (sw.V && !sw.Q) {
    Stats stats;
    add_cdt_stats(stats, cdt);
    add_mesh_stats(stats, report);
    stats.add_ms("triangulate_ms", ms);
    std::fputs(("\nStatistics:\n" + stats.format("text")).c_str(), stdout);
  }
  return exit_ok;
}

}  // namespace

Command add_triangle(CLI::App& parent) {
  auto args = std::make_shared<TriangleArgs>();
  CLI::App* app = parent.add_subcommand("triangle", "Triangle's command line: tessera triangle -pq30a0.1 FILE.poly");
  app->prefix_command();
  app->footer(std::string(
                  "Reads FILE.poly with -p, else FILE.node; writes FILE.1.node, FILE.1.ele, FILE.1.poly (with -p or -c), "
                  "FILE.1.edge (-e), FILE.1.neigh (-n) in Triangle's formats.\nSwitches: p (PSLG), q[angle] (quality, "
                  "default 20), a[area] (with a number: largest area; without: the regional limits of the .poly), A "
                  "(regional attributes in .ele), c (keep the convex hull), D (conforming Delaunay), e (write .edge), n "
                  "(write .neigh), z (number from 0 where the input does not say), Q (quiet), V (statistics), S[count] "
                  "(at most count Steiner points), B (no boundary markers), P (no .poly), N (no .node), E (no .ele), O "
                  "(ignore holes), Y (no Steiner points on boundary segments; YY: on any segment). Any other switch is "
                  "an error.\n\n") +
              kExitCodeHelp);
  return {app, [app, args] {
            args->raw = app->remaining();
            return run_triangle(*args);
          }};
}

}  // namespace tessera::cli
