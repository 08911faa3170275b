# The `kcvt` command-line tool.
add_executable(kcvt
  kcvt/kcvt_main.cxx
  kcvt/kcvt_options.cxx
  kcvt/kcvt_progress.cxx
  kcvt/kcvt_remesh.cxx
  kcvt/kcvt_render.cxx
  kcvt/kcvt_fields.cxx
  kcvt/kcvt_io.cxx
  kcvt/kcvt_convert.cxx
  kcvt/kcvt_eval.cxx
  kcvt/kcvt_report.cxx)
target_link_libraries(kcvt PRIVATE
  KappaCVT::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
  VTK::IOGeometry VTK::IOImage VTK::IOLegacy VTK::IOPLY VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType)
vtk_module_autoinit(TARGETS kcvt MODULES KappaCVT::Filters VTK::IOXML VTK::IOPLY
  VTK::RenderingOpenGL2 VTK::RenderingFreeType)
target_compile_definitions(kcvt PRIVATE KAPPACVT_VERSION="${PROJECT_VERSION}")
install(TARGETS kcvt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
