cmake_minimum_required(VERSION 3.25)
project(Tessera VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact Delaunay triangulations and Voronoi diagrams")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TESSERA_WERROR "Treat warnings as errors" OFF)
option(TESSERA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TESSERA_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(TESSERA_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(TESSERA_BUILD_PYTHON "Build the tessera Python module (pybind11, numpy)" ${PROJECT_IS_TOP_LEVEL})
# Off by default: the library then runs on any x86-64 and still takes the AVX2 in-sphere
# filter where the processor has it (a runtime choice, src/kernel/filters.hpp).
option(TESSERA_NATIVE "Compile for this machine's processor only (-march=native)" OFF)

# Warnings and sanitizers apply to our own targets only, through this interface target.
add_library(tessera_options INTERFACE)
target_compile_options(tessera_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${TESSERA_WERROR}>:-Werror>)
if(TESSERA_SANITIZE)
  target_compile_options(tessera_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(tessera_options INTERFACE -fsanitize=address,undefined)
endif()
# -march=native enables FMA, which would contract the filters' and the expansions' a*b+c
# (DESIGN.md, "The exact kernel"): -ffp-contract=off with it (the library's targets have it
# anyway, src/CMakeLists.txt).
if(TESSERA_NATIVE)
  target_compile_options(tessera_options INTERFACE -march=native -ffp-contract=off)
endif()

add_subdirectory(src)
add_subdirectory(cli)

# CGAL is never a dependency of the library: the benchmarks compare with it and one test takes
# it as its oracle. Found once here, so that both directories see its CMake modules.
if(TESSERA_BUILD_TESTS OR TESSERA_BUILD_BENCH)
  find_package(CGAL QUIET)
endif()

if(TESSERA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TESSERA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# After enable_testing(): python/ registers its pytest files with CTest.
if(TESSERA_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Installation as a CMake package: find_package(Tessera) gives Tessera::kernel,
# Tessera::tessera and Tessera::io (src/CMakeLists.txt).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/tessera DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tessera_kernel tessera tessera_io EXPORT TesseraTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT TesseraTargets NAMESPACE Tessera::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Tessera)
configure_package_config_file(cmake/TesseraConfig.cmake.in
        ${CMAKE_CURRENT_BINARY_DIR}/TesseraConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Tessera)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TesseraConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TesseraConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/TesseraConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Tessera)
