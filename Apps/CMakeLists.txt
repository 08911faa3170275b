# The `kcvt` command-line tool: its code in an object library that the fuzz test
# (Testing/Fuzz) runs in-process too, and main() alone in kcvt.cxx.
add_library(kcvt_cli OBJECT
  kcvt/kcvt_main.cxx
  kcvt/kcvt_options.cxx
  kcvt/kcvt_progress.cxx
  kcvt/kcvt_remesh.cxx
  kcvt/kcvt_render.cxx
  kcvt/kcvt_fields.cxx
  kcvt/kcvt_io.cxx
  kcvt/kcvt_messages.cxx
  kcvt/kcvt_sizes.cxx
  kcvt/kcvt_convert.cxx
  kcvt/kcvt_eval.cxx
  kcvt/kcvt_report.cxx)
target_link_libraries(kcvt_cli PUBLIC
  KappaCVT::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
  VTK::IOGeometry VTK::IOImage VTK::IOLegacy VTK::IOPLY VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType)
target_compile_definitions(kcvt_cli PRIVATE KAPPACVT_VERSION="${PROJECT_VERSION}")
target_include_directories(kcvt_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/kcvt")
add_executable(kcvt kcvt/kcvt.cxx)
target_link_libraries(kcvt PRIVATE kcvt_cli)
kcvt_sanitizer_defaults(kcvt)
vtk_module_autoinit(TARGETS kcvt_cli kcvt MODULES KappaCVT::Filters VTK::IOXML VTK::IOPLY
  VTK::RenderingOpenGL2 VTK::RenderingFreeType)
install(TARGETS kcvt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
