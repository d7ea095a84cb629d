find_package(GTest REQUIRED)
find_path(GMP_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
include(GoogleTest)

# GMP is the oracle of the predicate tests only; the library itself never links it.
add_library(tessera_test_support INTERFACE)
target_include_directories(tessera_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support
                           ${PROJECT_SOURCE_DIR}/src ${GMP_INCLUDE_DIR})
# The tests see the library's inline filters, as its own code does (kernel/filters.hpp).
target_compile_definitions(tessera_test_support INTERFACE TESSERA_INLINE_PREDICATES)
target_compile_options(tessera_test_support INTERFACE -ffp-contract=off)
target_link_libraries(tessera_test_support INTERFACE tessera_io tessera_options
                      GTest::gtest GTest::gtest_main ${GMPXX_LIBRARY} ${GMP_LIBRARY})

# One test executable per source file under tests/<capability>/.
function(tessera_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tessera_test_support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

tessera_test(test_predicates kernel/test_predicates.cpp)
tessera_test(test_predicates_d kernel/test_predicates_d.cpp)
tessera_test(test_perturbation kernel/test_perturbation.cpp)
tessera_test(test_range kernel/test_range.cpp)
tessera_test(test_expansion kernel/test_expansion.cpp)
tessera_test(test_spatial_sort kernel/test_spatial_sort.cpp)

# The long GMP agreement run: 10^6 cases per predicate. `ctest -L long`.
add_executable(long_predicates kernel/long_predicates.cpp)
target_link_libraries(long_predicates PRIVATE tessera_test_support)
add_test(NAME long_predicates COMMAND long_predicates 1000000)
set_tests_properties(long_predicates PROPERTIES LABELS long TIMEOUT 3000)
# The weighted triangulations' fuzz at full size: 10^5 operations each.
foreach(dim 2 3)
  add_test(NAME long_regular${dim}_fuzz COMMAND test_regular${dim} --gtest_filter=*Fuzz*)
  set_tests_properties(long_regular${dim}_fuzz PROPERTIES LABELS long TIMEOUT 3000 ENVIRONMENT TESSERA_LONG_FUZZ=1)
endforeach()

tessera_test(test_tds2 tds2/test_tds2.cpp)
tessera_test(test_tds3 tds3/test_tds3.cpp)
tessera_test(test_delaunay2 delaunay2/test_delaunay2.cpp)
tessera_test(test_delaunay2_algorithms delaunay2/test_algorithms.cpp)
tessera_test(test_voronoi2 voronoi2/test_voronoi2.cpp)
tessera_test(test_largest_empty_circle voronoi2/test_largest_empty_circle.cpp)
tessera_test(test_largest_empty_sphere voronoi3/test_largest_empty_sphere.cpp)
tessera_test(test_voronoi3 voronoi3/test_voronoi3.cpp)
tessera_test(test_power3 voronoi3/test_power3.cpp)
tessera_test(test_delaunay2_dynamic delaunay2/test_dynamic.cpp)
tessera_test(test_delaunay3 delaunay3/test_delaunay3.cpp)
tessera_test(test_delaunay3_dynamic delaunay3/test_dynamic.cpp)
tessera_test(test_engine3 delaunay3/test_engine3.cpp)
tessera_test(test_regular3 delaunay3/test_regular3.cpp)
tessera_test(test_engine2 delaunay2/test_engine2.cpp)
tessera_test(test_regular2 delaunay2/test_regular2.cpp)
# CGAL's regular triangulations are the oracle of Regular2/3 (test-only, as GMP is for the
# predicates): built where CGAL is found (scripts/deps installs libcgal-dev).
if(CGAL_FOUND)
  tessera_test(test_regular_cgal delaunay3/test_regular_cgal.cpp)
  target_link_libraries(test_regular_cgal PRIVATE CGAL::CGAL)
  tessera_test(test_alpha_cgal shape/test_alpha_cgal.cpp)
  target_link_libraries(test_alpha_cgal PRIVATE CGAL::CGAL)
  # GCC 12 warns inside CGAL's exact kernel (boost tuples): not our code.
  target_compile_options(test_alpha_cgal PRIVATE -Wno-maybe-uninitialized)
  target_compile_definitions(test_alpha_cgal PRIVATE TESSERA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
else()
  message(STATUS "test_regular_cgal: CGAL not found, not built")
endif()
# Real data from the project's shared folder (tests skip what is not there).
foreach(test test_engine2 test_engine3)
  target_compile_definitions(${test} PRIVATE TESSERA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
endforeach()
tessera_test(test_cdt2 cdt2/test_cdt2.cpp)
tessera_test(test_refine cdt2/test_refine.cpp)

tessera_test(test_arrays arrays/test_arrays.cpp)
tessera_test(test_proximity proximity/test_proximity.cpp)
tessera_test(test_interpolate interp/test_interpolate.cpp)
tessera_test(test_quality quality/test_quality.cpp)
tessera_test(test_alpha shape/test_alpha.cpp)
tessera_test(test_alpha_manifold shape/test_alpha_manifold.cpp)
tessera_test(test_union_of_balls shape/test_union_of_balls.cpp)
target_compile_definitions(test_alpha_manifold PRIVATE TESSERA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
tessera_test(test_curve_crust reconstruct/test_curve_crust.cpp)
tessera_test(test_cocone reconstruct/test_cocone.cpp)
tessera_test(test_surface_mesh mesh/test_surface_mesh.cpp)
target_compile_definitions(test_surface_mesh PRIVATE TESSERA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
target_compile_definitions(test_cocone PRIVATE TESSERA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
target_compile_definitions(test_curve_crust PRIVATE TESSERA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")

tessera_test(test_io io/test_io.cpp)
target_compile_definitions(test_io PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tessera_test(test_pslg io/test_pslg.cpp)

# Full-size adversarial inputs (Release only in scripts/test): `ctest -L adversarial`.
add_executable(test_delaunay2_adversarial delaunay2/test_adversarial.cpp)
target_link_libraries(test_delaunay2_adversarial PRIVATE tessera_test_support)
gtest_discover_tests(test_delaunay2_adversarial DISCOVERY_TIMEOUT 60 PROPERTIES LABELS adversarial)
add_executable(test_delaunay3_adversarial delaunay3/test_adversarial.cpp)
target_link_libraries(test_delaunay3_adversarial PRIVATE tessera_test_support)
gtest_discover_tests(test_delaunay3_adversarial DISCOVERY_TIMEOUT 60 PROPERTIES LABELS adversarial)
add_executable(test_refine_adversarial cdt2/test_refine_adversarial.cpp)
target_link_libraries(test_refine_adversarial PRIVATE tessera_test_support)
gtest_discover_tests(test_refine_adversarial DISCOVERY_TIMEOUT 60 PROPERTIES LABELS adversarial)

# End-to-end tests of the `tessera` command: the built binary run on files.
tessera_test(test_cli cli/test_cli.cpp)
target_compile_definitions(test_cli PRIVATE TESSERA_CLI_PATH="$<TARGET_FILE:tessera_cli>"
                           TESSERA_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                           TESSERA_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
add_dependencies(test_cli tessera_cli)
