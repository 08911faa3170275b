# Benchmarks: Google Benchmark binaries (not tests; run them by hand or by the scripts here).
find_package(benchmark REQUIRED)

function(kcvt_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE KappaCVT::Core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE KCVT_SHARED_MESHES="${KAPPACVT_SHARED_MESHES}")
endfunction()
kcvt_add_benchmark(bench_metrics)
kcvt_add_benchmark(bench_size_fields)
kcvt_add_benchmark(bench_rvd)
kcvt_add_benchmark(bench_segmentation)
kcvt_add_benchmark(bench_stitching)
# The CGAL isotropic_remeshing peer of Benchmarks/table1 (a plain tool, not Google Benchmark).
find_package(CGAL REQUIRED)
add_executable(cgal_isotropic_peer cgal_isotropic_peer.cpp)
target_link_libraries(cgal_isotropic_peer PRIVATE KappaCVT::Core CGAL::CGAL)
