# pvpython tests: the built plugin loaded by its exact path, and `import kappacvt`.
find_program(KAPPACVT_PVPYTHON pvpython REQUIRED)
function(kcvt_add_pvpython_test name script)
  add_test(NAME Python.${name}
    COMMAND "${KAPPACVT_PVPYTHON}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${ARGN})
  set_tests_properties(Python.${name} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${KAPPACVT_PYTHONPATH}")
endfunction()

kcvt_add_pvpython_test(PluginRemeshQuality test_plugin_remesh_quality.py "${KAPPACVT_PLUGIN_FILE}")
kcvt_add_pvpython_test(ImportKappaCVT test_import_kappacvt.py)
kcvt_add_pvpython_test(PluginPipeline test_plugin_pipeline.py "${KAPPACVT_PLUGIN_FILE}"
  "${CMAKE_SOURCE_DIR}/Testing/Data")
