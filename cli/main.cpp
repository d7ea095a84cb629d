// The `tessera` command: subcommands delaunay, voronoi, graph, interpolate, quality, check,
// empty, cdt, mesh and triangle (one file each). Every
// failure becomes one line on stderr and a documented exit code (common.hpp).
#include <cstdio>
#include <new>

#include "common.hpp"
#include "tessera/error.hpp"

int main(int argc, char** argv) {
  using namespace tessera::cli;
  CLI::App app{"Exact Delaunay triangulations and Voronoi diagrams.", "tessera"};
  app.set_version_flag("--version", "tessera " TESSERA_VERSION);
  app.require_subcommand(1);
  app.footer(std::string("Run 'tessera COMMAND --help' for the options of a command.\n\n") + kExitCodeHelp);
  const Command commands[] = {add_delaunay(app), add_voronoi(app), add_graph(app), add_interpolate(app),
                              add_quality(app), add_check(app), add_empty(app), add_cdt(app),
                              add_mesh(app), add_triangle(app), add_alpha(app), add_reconstruct(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version requests are "errors" with exit code 0 in CLI11; they print themselves.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string where = "tessera";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    std::fprintf(stderr, "%s: usage error: %s (see '%s --help')\n", where.c_str(), e.what(), where.c_str());
    return exit_usage;
  }

  for (const Command& command : commands) {
    if (!command.app->parsed()) continue;
    const std::string name = "tessera " + command.app->get_name();
    try {
      return command.run();
    } catch (const UsageError& e) {
      std::fprintf(stderr, "%s: usage error: %s\n", name.c_str(), e.what());
      return exit_usage;
    } catch (const tessera::InputError& e) {
      // Already FILE:LINE:COL: what, the form editors and compilers use.
      std::fprintf(stderr, "%s\n", e.what());
      return exit_input;
    } catch (const tessera::OutputError& e) {
      std::fprintf(stderr, "%s: output error: %s\n", name.c_str(), e.what());
      return exit_output;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "%s: out of memory\n", name.c_str());
      return exit_failure;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: error: %s\n", name.c_str(), e.what());
      return exit_failure;
    }
  }
  return exit_usage;
}
