# The `tessera` command. CLI11 is header-only (Debian: libcli11-dev).
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
include(GNUInstallDirs)

add_executable(tessera_cli main.cpp common.cpp delaunay.cpp voronoi.cpp graph.cpp interpolate.cpp quality.cpp check.cpp empty.cpp
               pslg.cpp cdt.cpp mesh.cpp triangle.cpp alpha.cpp reconstruct.cpp)
set_target_properties(tessera_cli PROPERTIES OUTPUT_NAME tessera)
target_compile_definitions(tessera_cli PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
target_link_libraries(tessera_cli PRIVATE tessera_io tessera_options CLI11::CLI11 Threads::Threads)
install(TARGETS tessera_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
