# KappaCVT::Core: the algorithms, pure C++17, no VTK.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)

set(kcvt_core_sources
  src/compatibility.cpp
  src/curvature.cpp
  src/cvt.cpp
  src/density.cpp
  src/lfs.cpp
  src/loop_refinement.cpp
  src/junctions.cpp
  src/mesh.cpp
  src/mesh_io.cpp
  src/metrics.cpp
  src/parallel.cpp
  src/piecewise_cvt.cpp
  src/primitives.cpp
  src/region_merging.cpp
  src/rdt.cpp
  src/rvd.cpp
  src/rvd_setup.cpp
  src/sampling.cpp
  src/segmentation.cpp
  src/stitch_boundary.cpp
  src/stitch_fill.cpp
  src/stitch_improve.cpp
  src/stitch_relax.cpp
  src/stitch_zipper.cpp
  src/stitching.cpp
  src/submesh.cpp
  src/surface_distance.cpp
  src/surface_fit.cpp
  src/topology.cpp
)
# Stages: one algorithm per .h/.cpp pair, listed here.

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
