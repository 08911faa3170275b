# The embedding example, built against the *installed* KappaCVT package: install this build
# into a scratch prefix, configure Examples/Cxx with find_package(KappaCVT), build, run.
add_test(NAME Example.CxxEmbedding
  COMMAND "${CMAKE_COMMAND}"
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/Examples/Cxx
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embedding
    -DVTK_DIR=${VTK_DIR}
    -DGENERATOR=${CMAKE_GENERATOR}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunEmbeddingExample.cmake")
set_tests_properties(Example.CxxEmbedding PROPERTIES LABELS example TIMEOUT 900 RUN_SERIAL ON)

if(KAPPACVT_BUILD_PARAVIEW_PLUGIN)
  add_test(NAME Example.PythonRemeshQuality
    COMMAND "${KAPPACVT_PVPYTHON}" --force-offscreen-rendering
            "${CMAKE_SOURCE_DIR}/Examples/Python/remesh_quality.py" "${KAPPACVT_PLUGIN_FILE}")
  set_tests_properties(Example.PythonRemeshQuality PROPERTIES LABELS example TIMEOUT 600)
endif()
