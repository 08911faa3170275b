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
# The XML's defaults, input domains, visibility hints, and README's enumeration table.
kcvt_add_pvpython_test(PluginXML test_plugin_xml.py "${KAPPACVT_PLUGIN_FILE}"
  "${CMAKE_SOURCE_DIR}/Testing/Data" "${CMAKE_SOURCE_DIR}/README.md")

# KappaCVT Remesh distributed over 2 and 4 MPI ranks under pvbatch equals the serial result.
find_program(KAPPACVT_PVBATCH pvbatch)
find_program(KAPPACVT_MPIRUN NAMES mpirun mpiexec)
if(KAPPACVT_PVBATCH AND KAPPACVT_MPIRUN)
  foreach(ranks 2 4)
    set(kcvt_mpi_dir "${CMAKE_CURRENT_BINARY_DIR}/mpi${ranks}")
    add_test(NAME Python.MPIRemesh${ranks}Ranks
      COMMAND "${KAPPACVT_MPIRUN}" --allow-run-as-root --oversubscribe -np ${ranks}
              "${KAPPACVT_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_remesh.py"
              "${KAPPACVT_PLUGIN_FILE}" "${CMAKE_SOURCE_DIR}/Testing/Data" "${kcvt_mpi_dir}" run)
    set_tests_properties(Python.MPIRemesh${ranks}Ranks PROPERTIES LABELS "python;mpi" TIMEOUT 300
      RUN_SERIAL ON FIXTURES_SETUP kcvt_mpi${ranks})
    kcvt_add_pvpython_test(MPIRemesh${ranks}RanksEqualsSerial test_mpi_remesh.py
      "${KAPPACVT_PLUGIN_FILE}" "${CMAKE_SOURCE_DIR}/Testing/Data" "${kcvt_mpi_dir}" compare)
    set_tests_properties(Python.MPIRemesh${ranks}RanksEqualsSerial PROPERTIES FIXTURES_REQUIRED kcvt_mpi${ranks})
  endforeach()
endif()
