# A VTK application that embeds KappaCVT through its installed CMake package (kappa-CVT
# remesh of a sphere).
#   cmake -S Examples/Cxx -B build-example -DCMAKE_PREFIX_PATH=<KappaCVT install prefix>
cmake_minimum_required(VERSION 3.16)
project(KappaCVTEmbeddingExample C CXX)

find_package(KappaCVT REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources)

add_executable(kcvt_embedding_example embedding_example.cxx)
target_link_libraries(kcvt_embedding_example PRIVATE KappaCVT::Filters VTK::FiltersSources)
vtk_module_autoinit(TARGETS kcvt_embedding_example MODULES KappaCVT::Filters VTK::FiltersSources)
