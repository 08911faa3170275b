# The VTK side: the KappaCVT::Filters module (Python-wrapped), the ParaView plugin, the CLI,
# and the CMake package that lets a VTK application find_package(KappaCVT).

set(kcvt_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonSystem
  FiltersCore FiltersGeneral FiltersSources
  IOCore IOGeometry IOImage IOLegacy IOPLY IOXML ParallelCore
  RenderingCore RenderingOpenGL2 RenderingFreeType)

option(KAPPACVT_WRAP_PYTHON "Wrap the VTK module for Python (import kappacvt)" ON)
if(KAPPACVT_WRAP_PYTHON)
  list(APPEND kcvt_vtk_components Python)
endif()
if(KAPPACVT_BUILD_PARAVIEW_PLUGIN)
  # PLATFORM.md: MPI before ParaView, and only the components we use.
  find_package(MPI REQUIRED COMPONENTS C)
  find_package(ParaView REQUIRED COMPONENTS RemotingServerManager VTKExtensionsCore)
endif()
find_package(VTK REQUIRED COMPONENTS ${kcvt_vtk_components})
message(STATUS "KappaCVT: building against VTK ${VTK_VERSION} from ${VTK_DIR}")

set(kcvt_python_destination "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
set(kcvt_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/KappaCVT")

vtk_module_scan(
  MODULE_FILES "${CMAKE_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES KappaCVT::Filters
  PROVIDES_MODULES kcvt_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${kcvt_modules}
  INSTALL_EXPORT KappaCVTFilters
  CMAKE_DESTINATION "${kcvt_cmake_destination}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/kappacvt"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "${PROJECT_VERSION_MAJOR}")

# `import kappacvt` gives the wrapped VTK classes (needs VTK's Python: ParaView's pvpython).
if(KAPPACVT_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES ${kcvt_modules}
    PYTHON_PACKAGE "kappacvt"
    MODULE_DESTINATION "${kcvt_python_destination}"
    BUILD_STATIC OFF
    INSTALL_HEADERS OFF
    TARGET KappaCVT::Python)
  set(kcvt_python_dir "${CMAKE_BINARY_DIR}/${kcvt_python_destination}/kappacvt")
  configure_file("${CMAKE_SOURCE_DIR}/Filters/Python/__init__.py"
    "${kcvt_python_dir}/__init__.py" COPYONLY)
  install(FILES "${CMAKE_SOURCE_DIR}/Filters/Python/__init__.py"
    DESTINATION "${kcvt_python_destination}/kappacvt")
  set(KAPPACVT_PYTHONPATH "${CMAKE_BINARY_DIR}/${kcvt_python_destination}")
endif()

if(KAPPACVT_BUILD_PARAVIEW_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS kcvt_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${kcvt_plugins}
    TARGET KappaCVT::Plugins
    INSTALL_EXPORT KappaCVTPlugins
    CMAKE_DESTINATION "${kcvt_cmake_destination}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    PLUGINS_FILE_NAME "kappacvt.plugins.xml"
    AUTOLOAD KappaCVT)
  set(KAPPACVT_PLUGIN_FILE
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/KappaCVT/KappaCVT.so")
endif()

add_subdirectory(Apps)

# CMake package: find_package(KappaCVT) -> KappaCVT::Core, KappaCVT::Filters.
include(CMakePackageConfigHelpers)
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${kcvt_cmake_destination}"
  FILE_NAME "KappaCVTFilters-vtk-module-find-packages.cmake"
  MODULES ${kcvt_modules})
configure_package_config_file(cmake/KappaCVTConfig.cmake.in
  "${CMAKE_BINARY_DIR}/KappaCVTConfig.cmake"
  INSTALL_DESTINATION "${kcvt_cmake_destination}")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/KappaCVTConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/KappaCVTConfig.cmake"
  "${CMAKE_BINARY_DIR}/KappaCVTConfigVersion.cmake"
  DESTINATION "${kcvt_cmake_destination}")
