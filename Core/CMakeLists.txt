# KappaCVT::Core: the algorithms, pure C++17, no VTK.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)

set(kcvt_core_sources
  # util/: parallel loops and the small helpers every stage shares
  src/util/parallel.cpp
  # mesh/: the triangle mesh, its I/O, pieces, topology, feature lines, test shapes, welding
  # and attribute transfer
  src/mesh/attribute_transfer.cpp
  src/mesh/feature_polylines.cpp
  src/mesh/features.cpp
  src/mesh/mesh.cpp
  src/mesh/mesh_io.cpp
  src/mesh/off_reader.cpp
  src/mesh/primitives.cpp
  src/mesh/refine.cpp
  src/mesh/repair.cpp
  src/mesh/submesh.cpp
  src/mesh/topology.cpp
  src/mesh/weld.cpp
  # fields/: local feature size, principal curvatures, density
  src/fields/curvature.cpp
  src/fields/density.cpp
  src/fields/lfs.cpp
  # segmentation/: compatibility, region merging, junctions and arcs
  src/segmentation/compatibility.cpp
  src/segmentation/junctions.cpp
  src/segmentation/region_merging.cpp
  src/segmentation/segmentation.cpp
  # cvt/: restricted Voronoi diagram, CVT, restricted Delaunay, per-piece CVT
  src/cvt/border_chains.cpp
  src/cvt/border_cvt.cpp
  src/cvt/cvt.cpp
  src/cvt/loop_refinement.cpp
  src/cvt/piece_features.cpp
  src/cvt/piecewise_cvt.cpp
  src/cvt/rdt.cpp
  src/cvt/rvd.cpp
  src/cvt/rvd_setup.cpp
  src/cvt/sampling.cpp
  # stitching/: boundaries, connectors, zippers, holes, relaxation and clean-up
  src/stitching/stitch_assembly.cpp
  src/stitching/stitch_border.cpp
  src/stitching/stitch_line_edges.cpp
  src/stitching/stitch_boundary.cpp
  src/stitching/stitch_collapse.cpp
  src/stitching/stitch_connectors.cpp
  src/stitching/stitch_fill.cpp
  src/stitching/dual_assembly.cpp
  src/stitching/dual_junction.cpp
  src/stitching/dual_partition.cpp
  src/stitching/dual_piece.cpp
  src/stitching/dual_split.cpp
  src/stitching/stitch_flip.cpp
  src/stitching/stitch_optimize.cpp
  src/stitching/stitch_relax.cpp
  src/stitching/stitch_split.cpp
  src/stitching/stitch_strips.cpp
  src/stitching/stitch_triangulate.cpp
  src/stitching/stitching.cpp
  # fitting/: the surface fit after the remesh
  src/fitting/surface_fit.cpp
  # metrics/: Table 1 metrics and surface distances
  src/metrics/metrics.cpp
  src/metrics/surface_distance.cpp
  # pipeline/: the whole remesh (remesh.h) and the stages' reports (report.h)
  src/pipeline/remesh.cpp
  src/pipeline/report.cpp
)
# One folder per stage under src/; one algorithm per .h/.cpp pair.

add_library(KappaCVTCore ${kcvt_core_sources})
add_library(KappaCVT::Core ALIAS KappaCVTCore)
set_target_properties(KappaCVTCore PROPERTIES
  EXPORT_NAME Core
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(KappaCVTCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kappacvt>")
# Private headers are included by folder: "stitching/stitch_detail.h".
target_include_directories(KappaCVTCore PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
# Third-party libraries stay private: Core's headers include none of them.
target_link_libraries(KappaCVTCore PRIVATE Eigen3::Eigen TBB::tbb CGAL::CGAL Threads::Threads)
target_compile_definitions(KappaCVTCore PRIVATE CGAL_EIGEN3_ENABLED)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(KappaCVTCore PRIVATE -Wall -Wextra)
endif()

# With the VTK module, Core joins the module's export set (the module links it); alone it
# has its own.
if(KAPPACVT_BUILD_VTK)
  set(kcvt_core_export KappaCVTFilters)
else()
  set(kcvt_core_export KappaCVTCoreTargets)
endif()
install(TARGETS KappaCVTCore EXPORT ${kcvt_core_export}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/kcvt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kappacvt)
if(NOT KAPPACVT_BUILD_VTK)
  install(EXPORT KappaCVTCoreTargets NAMESPACE KappaCVT::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/KappaCVT)
endif()
