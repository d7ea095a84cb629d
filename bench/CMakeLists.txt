# Benchmarks (Google Benchmark). CGAL is optional and used here only, as the reference the
# predicates are compared with; the library itself never depends on it.
find_package(benchmark REQUIRED)

add_executable(bench_predicates bench_predicates.cpp)
target_link_libraries(bench_predicates PRIVATE tessera benchmark::benchmark)
# The inline filters of predicates.hpp are compiled into this target: no contraction into
# fused multiply-adds, as for the library's kernel sources (src/CMakeLists.txt).
target_compile_options(bench_predicates PRIVATE -ffp-contract=off)
if(CGAL_FOUND)
  message(STATUS "bench_predicates: comparing with CGAL ${CGAL_VERSION}")
  # CGAL::CGAL adds -frounding-math (for its interval filters) to this whole target.
  target_link_libraries(bench_predicates PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_predicates PRIVATE TESSERA_HAVE_CGAL=1)
else()
  message(STATUS "bench_predicates: CGAL not found, benchmarking tessera only")
endif()
target_link_libraries(bench_predicates PRIVATE tessera_options)
# It measures the filters as the library's own code runs them: inline (kernel/filters.hpp).
target_compile_definitions(bench_predicates PRIVATE TESSERA_INLINE_PREDICATES)
target_include_directories(bench_predicates PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(bench_predicates PRIVATE -ffp-contract=off)

add_executable(bench_delaunay2 bench_delaunay2.cpp)
target_link_libraries(bench_delaunay2 PRIVATE tessera benchmark::benchmark tessera_options)
if(CGAL_FOUND)
  target_link_libraries(bench_delaunay2 PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_delaunay2 PRIVATE TESSERA_HAVE_CGAL=1)
endif()

# CDT and Delaunay refinement against CGAL's Constrained_Delaunay_triangulation_2 and
# Delaunay_mesher_2 (header-only; benchmark-only dependency).
add_executable(bench_cdt2 bench_cdt2.cpp)
target_link_libraries(bench_cdt2 PRIVATE tessera benchmark::benchmark tessera_options)
if(CGAL_FOUND)
  target_link_libraries(bench_cdt2 PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_cdt2 PRIVATE TESSERA_HAVE_CGAL=1)
endif()

add_executable(bench_voronoi2 bench_voronoi2.cpp)
target_link_libraries(bench_voronoi2 PRIVATE tessera benchmark::benchmark tessera_options)

add_executable(bench_interpolate bench_interpolate.cpp)
target_link_libraries(bench_interpolate PRIVATE tessera benchmark::benchmark tessera_options)

add_executable(bench_proximity bench_proximity.cpp)
target_link_libraries(bench_proximity PRIVATE tessera benchmark::benchmark tessera_options)

add_executable(optimality_experiments optimality_experiments.cpp)
target_link_libraries(optimality_experiments PRIVATE tessera tessera_options)
# The random flips are the tests' own (tests/support/random_flips.hpp).
target_include_directories(optimality_experiments PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

add_executable(memory_delaunay2 memory_delaunay2.cpp)
target_link_libraries(memory_delaunay2 PRIVATE tessera tessera_options)

add_executable(bench_dynamic3 bench_dynamic3.cpp)
target_link_libraries(bench_dynamic3 PRIVATE tessera benchmark::benchmark tessera_options)
if(CGAL_FOUND)
  target_link_libraries(bench_dynamic3 PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_dynamic3 PRIVATE TESSERA_HAVE_CGAL=1)
endif()

add_executable(bench_delaunay3 bench_delaunay3.cpp)
target_link_libraries(bench_delaunay3 PRIVATE tessera benchmark::benchmark tessera_options)
if(CGAL_FOUND)
  target_link_libraries(bench_delaunay3 PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_delaunay3 PRIVATE TESSERA_HAVE_CGAL=1)
  # CGAL's parallel build (Parallel_tag) needs TBB (Debian libtbb-dev; benchmarks only).
  find_package(TBB QUIET)
  if(TBB_FOUND)
    include(CGAL_TBB_support)
    target_link_libraries(bench_delaunay3 PRIVATE CGAL::TBB_support)
  endif()
endif()

# Regular2 / Regular3 against CGAL's Regular_triangulation_2 / _3.
add_executable(bench_regular bench_regular.cpp)
target_link_libraries(bench_regular PRIVATE tessera benchmark::benchmark tessera_options)
if(CGAL_FOUND)
  target_link_libraries(bench_regular PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_regular PRIVATE TESSERA_HAVE_CGAL=1)
endif()

add_executable(memory_delaunay3 memory_delaunay3.cpp)
target_link_libraries(memory_delaunay3 PRIVATE tessera tessera_options)

# Voronoi3 against voro++ (Debian's voro++-dev), a benchmark-only dependency: the target
# exists only where voro++ is found; the library never uses it.
find_path(VOROPP_INCLUDE_DIR voro++/voro++.hh)
find_library(VOROPP_LIBRARY voro++)
if(VOROPP_INCLUDE_DIR AND VOROPP_LIBRARY)
  add_executable(bench_voronoi3 bench_voronoi3.cpp)
  target_include_directories(bench_voronoi3 SYSTEM PRIVATE ${VOROPP_INCLUDE_DIR})
  target_link_libraries(bench_voronoi3 PRIVATE tessera benchmark::benchmark tessera_options ${VOROPP_LIBRARY})
else()
  message(STATUS "bench_voronoi3: voro++ not found, not built")
endif()

# The alpha complex against CGAL's Alpha_shape_3 (benchmark-only dependency).
add_executable(bench_alpha bench_alpha.cpp)
target_link_libraries(bench_alpha PRIVATE tessera_io benchmark::benchmark tessera_options)
target_compile_definitions(bench_alpha PRIVATE TESSERA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
if(CGAL_FOUND)
  target_link_libraries(bench_alpha PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_alpha PRIVATE TESSERA_HAVE_CGAL=1)
endif()

add_executable(memory_alpha memory_alpha.cpp)
target_link_libraries(memory_alpha PRIVATE tessera tessera_options)
