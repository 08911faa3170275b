# VTK C++ tests: one TestClassName.cxx per filter, numeric checks.
set(kcvt_cxx_tests
  TestAttributeTransfer
  TestCurvatureDominantSegmentation
  TestKappaCVTOFFReaderWriter
  TestRemeshQuality
  TestRestrictedCVT
  TestSizeFields
  TestWeldPoints)

foreach(t IN LISTS kcvt_cxx_tests)
  add_executable(${t} ${t}.cxx)
  target_link_libraries(${t} PRIVATE KappaCVT::Filters KappaCVT::Core
    VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::FiltersCore)
  target_include_directories(${t} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  vtk_module_autoinit(TARGETS ${t} MODULES KappaCVT::Filters)
  kcvt_sanitizer_defaults(${t})
  add_test(NAME Cxx.${t} COMMAND ${t} "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(Cxx.${t} PROPERTIES LABELS vtk TIMEOUT 300)
endforeach()
