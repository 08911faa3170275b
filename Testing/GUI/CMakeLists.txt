# ParaView as users meet it: the real GUI under Xvfb (label gui), and the pvpython
# examples of Examples/pvpython (label example).
find_program(KAPPACVT_PVPYTHON pvpython REQUIRED)
find_program(KAPPACVT_PARAVIEW paraview)
find_program(KAPPACVT_XVFB_RUN xvfb-run)
# The GUI checker needs only the standard library; /usr/bin/python3 is ParaView's Python.
find_program(KAPPACVT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(KAPPACVT_PYTHON3 python3)

# The test mesh, made at test time (fixture): Debian's libcgal-demo elk (3290 triangles,
# genus 1), else a generated thin slab (Testing/Data/make_slab.py).
set(kcvt_gui_data "${CMAKE_CURRENT_BINARY_DIR}/data")
set(kcvt_cgal_data "/usr/share/doc/libcgal-dev/data.tar.gz")
if(EXISTS "${kcvt_cgal_data}")
  set(kcvt_gui_mesh "${kcvt_gui_data}/data/meshes/elk.off")
  # The elk's kappa-CVT remesh is homeomorphic from about 1500 samples on (not below).
  set(kcvt_gui_samples 2000)
  add_test(NAME GUI.Data
    COMMAND "${CMAKE_COMMAND}" -E tar xzf "${kcvt_cgal_data}" data/meshes/elk.off
    WORKING_DIRECTORY "${kcvt_gui_data}")
else()
  set(kcvt_gui_mesh "${kcvt_gui_data}/slab.off")
  # The slab's kappa-CVT remesh is homeomorphic at 300 samples (Python.PluginPipeline).
  set(kcvt_gui_samples 300)
  add_test(NAME GUI.Data
    COMMAND "${KAPPACVT_PVPYTHON}" "${CMAKE_SOURCE_DIR}/Testing/Data/make_slab.py" "${kcvt_gui_mesh}")
endif()
file(MAKE_DIRECTORY "${kcvt_gui_data}")
set_tests_properties(GUI.Data PROPERTIES FIXTURES_SETUP kcvt_gui_mesh LABELS "gui;example")

# 1. The ParaView GUI loads the plugin, opens the mesh (File > Open), applies KappaCVT
#    Remesh, colours by SegmentId, saves a screenshot and the field data; then a checker
#    looks at both (RunGUITest.cmake).
if(KAPPACVT_PARAVIEW AND KAPPACVT_XVFB_RUN AND KAPPACVT_PYTHON3)
  add_test(NAME GUI.RemeshScreenshot
    COMMAND "${CMAKE_COMMAND}"
      "-DXVFB_RUN=${KAPPACVT_XVFB_RUN}" "-DPARAVIEW=${KAPPACVT_PARAVIEW}"
      "-DPYTHON=${KAPPACVT_PYTHON3}"
      "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/gui_remesh.py"
      "-DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/check_gui_result.py"
      "-DPLUGIN=${KAPPACVT_PLUGIN_FILE}" "-DMESH=${kcvt_gui_mesh}"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/remesh_screenshot"
      "-DSAMPLES=${kcvt_gui_samples}" -DTIMEOUT=400
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGUITest.cmake")
  # RUN_SERIAL: one X server and one GUI at a time, and the timings are not disturbed.
  set_tests_properties(GUI.RemeshScreenshot PROPERTIES LABELS gui TIMEOUT 600 RUN_SERIAL ON
    FIXTURES_REQUIRED kcvt_gui_mesh)
  # The committed comparison state, loaded in the GUI with its data file replaced by the
  # test mesh ("Choose File Names"), rendered: three views, and a screenshot of them.
  add_test(NAME GUI.LoadState
    COMMAND "${CMAKE_COMMAND}"
      "-DXVFB_RUN=${KAPPACVT_XVFB_RUN}" "-DPARAVIEW=${KAPPACVT_PARAVIEW}"
      "-DPYTHON=${KAPPACVT_PYTHON3}"
      "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/gui_load_state.py"
      "-DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/check_gui_result.py"
      "-DPLUGIN=${KAPPACVT_PLUGIN_FILE}" "-DMESH=${kcvt_gui_mesh}"
      "-DSTATE=${CMAKE_SOURCE_DIR}/Examples/pvpython/compare_methods.pvsm"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/load_state" -DMODE=state
      "-DRESOLUTION=1200 400" "-DSAMPLES=${kcvt_gui_samples}" -DTIMEOUT=400
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGUITest.cmake")
  set_tests_properties(GUI.LoadState PROPERTIES LABELS gui TIMEOUT 600 RUN_SERIAL ON
    FIXTURES_REQUIRED kcvt_gui_mesh)
  # The Properties panel of the plugin's filters, created from the Filters menu on the
  # segmented test mesh: Restricted CVT's Density Array (shown in Point Array mode only,
  # LFS by default, no integer array listed) and KappaCVT Remesh's per-Method properties
  # (QtTesting checks in gui_properties.xml); Segment Stitcher's Surface input domain.
  add_test(NAME GUI.PropertyPanels
    COMMAND "${CMAKE_COMMAND}"
      "-DXVFB_RUN=${KAPPACVT_XVFB_RUN}" "-DPARAVIEW=${KAPPACVT_PARAVIEW}"
      "-DPYTHON=${KAPPACVT_PYTHON3}"
      "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/gui_properties.py"
      "-DTEST_SCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/gui_properties.xml"
      "-DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/check_gui_result.py"
      "-DPLUGIN=${KAPPACVT_PLUGIN_FILE}" "-DMESH=${kcvt_gui_mesh}"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/property_panels" -DMODE=properties
      "-DSAMPLES=${kcvt_gui_samples}" -DTIMEOUT=400
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGUITest.cmake")
  set_tests_properties(GUI.PropertyPanels PROPERTIES LABELS gui TIMEOUT 600 RUN_SERIAL ON
    FIXTURES_REQUIRED kcvt_gui_mesh)
else()
  message(STATUS "KappaCVT: GUI test skipped (needs paraview, xvfb-run and python3)")
endif()

# 2. Examples/pvpython: the Table 1 comparison, and its state file.
set(kcvt_pvpython_examples "${CMAKE_SOURCE_DIR}/Examples/pvpython")
add_test(NAME Example.PvpythonCompareMethods
  COMMAND "${KAPPACVT_PVPYTHON}" --force-offscreen-rendering
          "${kcvt_pvpython_examples}/compare_methods.py" "${kcvt_gui_mesh}" ${kcvt_gui_samples}
          --plugin "${KAPPACVT_PLUGIN_FILE}")
# The three rows are printed, and the kappa-CVT one has 0 errors and is homeomorphic.
set_tests_properties(Example.PvpythonCompareMethods PROPERTIES LABELS example TIMEOUT 600
  FIXTURES_REQUIRED kcvt_gui_mesh
  PASS_REGULAR_EXPRESSION "\nKappaCVT +0 +[^\n]* yes +[0-9]+ +[0-9.]+\nUniform CVT [^\n]*\nLFS CVT "
  FAIL_REGULAR_EXPRESSION "Traceback|Error")
add_test(NAME Example.PvpythonMakeState
  COMMAND "${KAPPACVT_PVPYTHON}" --force-offscreen-rendering
          "${kcvt_pvpython_examples}/make_state.py" "${CMAKE_CURRENT_BINARY_DIR}/compare_methods_test.pvsm"
          --mesh "${kcvt_gui_mesh}" --plugin "${KAPPACVT_PLUGIN_FILE}" -n ${kcvt_gui_samples})
set_tests_properties(Example.PvpythonMakeState PROPERTIES LABELS example TIMEOUT 600
  FIXTURES_REQUIRED kcvt_gui_mesh FIXTURES_SETUP kcvt_gui_state)
add_test(NAME Example.PvpythonLoadState
  COMMAND "${KAPPACVT_PVPYTHON}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/test_load_state.py" "${KAPPACVT_PLUGIN_FILE}"
          "${CMAKE_CURRENT_BINARY_DIR}/compare_methods_test.pvsm" "${kcvt_gui_mesh}"
          "${kcvt_pvpython_examples}/compare_methods.pvsm")
set_tests_properties(Example.PvpythonLoadState PROPERTIES LABELS example TIMEOUT 600
  FIXTURES_REQUIRED "kcvt_gui_mesh;kcvt_gui_state")
