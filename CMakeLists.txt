cmake_minimum_required(VERSION 3.16)
project(KappaCVT VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Isotropic remeshing by restricted CVT on curvature-dominant segments")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KAPPACVT_BUILD_VTK "Build the VTK module KappaCVT::Filters, the kcvt CLI and their tests" ON)
option(KAPPACVT_BUILD_PARAVIEW_PLUGIN
  "Build against ParaView and build the KappaCVT plugin (OFF: plain VTK, set VTK_DIR)" ON)
option(KAPPACVT_BUILD_TESTING "Build the tests" ON)
option(KAPPACVT_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(KAPPACVT_SANITIZE
  "Build with AddressSanitizer and UndefinedBehaviorSanitizer (any finding is fatal)" OFF)

include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed libraries and executables find each other and VTK/ParaView.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# Where the shared real meshes live (benchmarks and some CI tests read them, never copy them).
set(KAPPACVT_SHARED_MESHES "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data/meshes"
  CACHE PATH "Folder with the shared test meshes (toy_elk_vmas.off, ...)")

if(KAPPACVT_BUILD_TESTING)
  enable_testing()
endif()

# The sanitized build (DESIGN §17): our code instrumented, VTK/ParaView/CGAL's compiled parts
# not. kcvt_sanitizer_defaults(TARGET) gives an executable the default sanitizer options of
# cmake/sanitizer_options.cpp (nothing without KAPPACVT_SANITIZE).
if(KAPPACVT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_library(kcvt_sanitizer_options OBJECT cmake/sanitizer_options.cpp)
endif()
function(kcvt_sanitizer_defaults target)
  if(KAPPACVT_SANITIZE)
    target_sources(${target} PRIVATE $<TARGET_OBJECTS:kcvt_sanitizer_options>)
  endif()
endfunction()

add_subdirectory(Core)

if(KAPPACVT_BUILD_VTK)
  include(cmake/KappaCVTVTK.cmake)
endif()

if(KAPPACVT_BUILD_TESTING)
  add_subdirectory(Testing)
endif()
if(KAPPACVT_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
