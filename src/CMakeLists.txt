# Three libraries, by layer, so that a user links what they use:
#   Tessera::kernel   exact predicates, range check, spatial sort: no dependency
#   Tessera::tessera  the structures and algorithms (OpenMP for the parallel builds)
#   Tessera::io       readers and writers (libpng for the rasters)
# Private headers are included as "kernel/...", "delaunay2/...", relative to src/.
function(tessera_library target export_name)
  add_library(${target} ${ARGN})
  add_library(Tessera::${export_name} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:tessera_options>)
  # The library's own code inlines the predicates' filters (kernel/filters.hpp).
  # Their error bounds assume every a*b+c rounded twice: no fused multiply-add anywhere they
  # are inlined (DESIGN.md, "The exact kernel").
  target_compile_definitions(${target} PRIVATE TESSERA_INLINE_PREDICATES)
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${export_name})
endfunction()

tessera_library(tessera_kernel kernel
  kernel/error.cpp
  kernel/exported_predicates.cpp
  kernel/expansion.cpp
  kernel/predicates.cpp
  kernel/predicates_d.cpp
  kernel/range.cpp
  kernel/spatial_sort.cpp
)
# Expansion arithmetic relies on every a*b+c being rounded twice: a fused multiply-add
# would silently break two_sum / two_product (DESIGN.md, "The exact kernel").
set_source_files_properties(kernel/expansion.cpp kernel/predicates.cpp kernel/predicates_d.cpp
  kernel/exported_predicates.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

tessera_library(tessera tessera
  tds2/tds2.cpp
  tds2/vertex_stars.cpp
  tds3/tds3.cpp
  delaunay2/assemble.cpp
  delaunay2/delaunay2.cpp
  delaunay2/divide_conquer.cpp
  delaunay2/dynamic.cpp
  delaunay2/locate.cpp
  delaunay2/insert.cpp
  delaunay2/insert_power.cpp
  delaunay2/parallel.cpp
  delaunay2/lawson_flip.cpp
  delaunay2/lifting_map.cpp
  delaunay2/validate.cpp
  delaunay2/regular2.cpp
  delaunay2/validate_triangles.cpp
  cdt2/cdt2.cpp
  cdt2/domain.cpp
  cdt2/insert.cpp
  cdt2/insert_segment.cpp
  cdt2/refine.cpp
  cdt2/refine_conforming.cpp
  cdt2/validate.cpp
  delaunay3/delaunay3.cpp
  delaunay3/insert.cpp
  delaunay3/insert_power.cpp
  delaunay3/parallel.cpp
  delaunay3/locate.cpp
  delaunay3/remove.cpp
  delaunay3/validate.cpp
  delaunay3/regular3.cpp
  arrays/arrays.cpp
  arrays/arrays2.cpp
  arrays/arrays3.cpp
  arrays/cells3.cpp
  proximity/delaunay_graph.cpp
  proximity/edges.cpp
  proximity/euclidean_mst.cpp
  proximity/gabriel.cpp
  proximity/graph_kind.cpp
  proximity/nearest_neighbors.cpp
  proximity/proximity3.cpp
  proximity/relative_neighborhood.cpp
  quality/quality.cpp
  voronoi2/circumcenter.cpp
  voronoi2/clip_cells.cpp
  voronoi2/default_box.cpp
  voronoi2/largest_empty_circle.cpp
  voronoi2/voronoi2.cpp
  voronoi3/largest_empty_sphere.cpp
  voronoi3/voronoi3.cpp
  voronoi3/format_cell.cpp
  interp/interpolate.cpp
  interp/natural_neighbor.cpp
  shape/alpha_complex.cpp
  shape/alpha_shape.cpp
  shape/alpha_manifold.cpp
  shape/solid_boundary.cpp
  shape/union_of_balls.cpp
  shape/alpha_persistence.cpp
  reconstruct/curve_crust.cpp
  reconstruct/cocone.cpp
  mesh/surface_mesh.cpp
)
target_link_libraries(tessera PUBLIC tessera_kernel)
# OpenMP (GCC's libgomp) runs the parallel rounds of the builds (delaunay2/3 parallel.cpp).
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(tessera PRIVATE OpenMP::OpenMP_CXX)

tessera_library(tessera_io io
  io/atomic_file.cpp
  io/read_geojson.cpp
  io/read_node.cpp
  io/read_points.cpp
  io/read_poly.cpp
  io/read_text.cpp
  io/read_wkt.cpp
  io/read_ply.cpp
  io/source.cpp
  io/svg.cpp
  io/write_geojson.cpp
  io/write_graph.cpp
  io/write_surface.cpp
  io/write_mesh.cpp
  io/write_raster.cpp
  io/write_tetmesh.cpp
  io/write_cells3.cpp
  io/write_cdt.cpp
  io/write_alpha.cpp
  io/formats.cpp
)
target_link_libraries(tessera_io PUBLIC tessera)
# libpng (Debian libpng-dev) writes the raster pictures (io/write_raster.cpp).
find_package(PNG REQUIRED)
target_link_libraries(tessera_io PRIVATE PNG::PNG)
