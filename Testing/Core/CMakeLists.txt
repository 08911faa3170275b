# Core tests: GoogleTest, generated shapes, no VTK.
find_package(GTest REQUIRED)
include(GoogleTest)

# Real data shipped by Debian's libcgal-demo (extracted at build time) for tests that
# want a real mesh; tests skip when it is absent.
set(KAPPACVT_CGAL_DATA "/usr/share/doc/libcgal-dev/data.tar.gz")

function(kcvt_add_core_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE KappaCVT::Core GTest::gtest GTest::gtest_main)
  kcvt_sanitizer_defaults(${name})
  set_property(GLOBAL APPEND PROPERTY KAPPACVT_CORE_TEST_TARGETS ${name})
  target_compile_definitions(${name} PRIVATE
    KCVT_SHARED_MESHES="${KAPPACVT_SHARED_MESHES}" KCVT_CGAL_DATA="${KAPPACVT_CGAL_DATA}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
endfunction()

kcvt_add_core_test(test_mesh)
kcvt_add_core_test(test_mesh_io)
kcvt_add_core_test(test_weld)
kcvt_add_core_test(test_attribute_transfer)
kcvt_add_core_test(test_topology)
# It also tests the edge sorts of Core/src/util/edge_key.h.
target_include_directories(test_topology PRIVATE "${PROJECT_SOURCE_DIR}/Core/src")
kcvt_add_core_test(test_features)
kcvt_add_core_test(test_metrics)
kcvt_add_core_test(test_curvature)
kcvt_add_core_test(test_lfs)
kcvt_add_core_test(test_rvd)
kcvt_add_core_test(test_cvt)
kcvt_add_core_test(test_boundary)
kcvt_add_core_test(test_feature_remesh)
kcvt_add_core_test(test_segmentation)
kcvt_add_core_test(test_junctions)
kcvt_add_core_test(test_piecewise_cvt)
kcvt_add_core_test(test_stitching)
kcvt_add_core_test(test_dual_assembly)
kcvt_add_core_test(test_dual_clean_up)
# It tests private kernels of Core/src/stitching (and includes CGAL through them).
target_include_directories(test_dual_clean_up PRIVATE "${PROJECT_SOURCE_DIR}/Core/src")
kcvt_add_core_test(test_remesh_topology)
kcvt_add_core_test(test_surface_fit)
kcvt_add_core_test(test_kcvt_pipeline)
kcvt_add_core_test(test_coarse_input)
kcvt_add_core_test(test_repair)
