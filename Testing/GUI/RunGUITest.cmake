# GUI test driver (cmake -P): the real `paraview` under Xvfb runs SCRIPT (gui_remesh.py,
# gui_load_state.py or gui_properties.py), then plays TEST_SCRIPT (a QtTesting .xml whose
# failed checks make paraview exit with 1; default: none), then check_gui_result.py checks
# the screenshot and the field data (or, for MODE=properties, result.json).
#   -DXVFB_RUN= -DPARAVIEW= -DPYTHON= -DSCRIPT= -DCHECKER= -DPLUGIN= -DMESH= -DWORK_DIR=
#   -DSAMPLES= [-DMODE=remesh|state|properties] [-DSTATE=file.pvsm] [-DTEST_SCRIPT=file.xml]
#   [-DRESOLUTION="W H"] [-DTIMEOUT=s]
foreach(var XVFB_RUN PARAVIEW PYTHON SCRIPT CHECKER PLUGIN MESH WORK_DIR SAMPLES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "RunGUITest.cmake: -D${var}= is required")
  endif()
endforeach()
if(NOT DEFINED RESOLUTION)
  set(RESOLUTION "800 600")
endif()
if(NOT DEFINED MODE)
  set(MODE remesh)
endif()
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 400)
endif()
if(NOT EXISTS "${MESH}")
  message(FATAL_ERROR "the mesh ${MESH} is missing (the fixture test GUI.Data makes it)")
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/xdg-runtime" "${WORK_DIR}/config")
# Qt wants a private runtime folder; the user's settings stay out of it (--dr, and a
# scratch XDG_CONFIG_HOME so that nothing is written into the user's ParaView settings).
file(CHMOD "${WORK_DIR}/xdg-runtime" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
set(ENV{XDG_RUNTIME_DIR} "${WORK_DIR}/xdg-runtime")
set(ENV{XDG_CONFIG_HOME} "${WORK_DIR}/config")
set(ENV{KCVT_PLUGIN} "${PLUGIN}")
set(ENV{KCVT_MESH} "${MESH}")
set(ENV{KCVT_OUTPUT} "${WORK_DIR}")
set(ENV{KCVT_SAMPLES} "${SAMPLES}")
set(ENV{KCVT_RESOLUTION} "${RESOLUTION}")
# The scripts import gui_result.py from their own folder.
get_filename_component(script_dir "${SCRIPT}" DIRECTORY)
set(ENV{PYTHONPATH} "${script_dir}:$ENV{PYTHONPATH}")
if(DEFINED STATE)
  set(ENV{KCVT_STATE} "${STATE}")
endif()
# An empty QtTesting script: with --exit, ParaView quits once it (and --script) ran.
if(NOT DEFINED TEST_SCRIPT)
  set(TEST_SCRIPT "${WORK_DIR}/exit.xml")
  file(WRITE "${TEST_SCRIPT}" "<?xml version=\"1.0\" ?>\n<pqevents>\n</pqevents>\n")
endif()

string(TIMESTAMP start "%s")
execute_process(
  COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x1024x24"
          "${PARAVIEW}" --dr "--script=${SCRIPT}" "--test-script=${TEST_SCRIPT}" --exit
  WORKING_DIRECTORY "${WORK_DIR}"
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE out
  TIMEOUT ${TIMEOUT})
string(TIMESTAMP stop "%s")
math(EXPR seconds "${stop} - ${start}")
message(STATUS "paraview (under xvfb-run) exited with '${rc}' after ${seconds} s; its output:\n${out}")
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "paraview failed: ${rc}")
endif()

execute_process(
  COMMAND "${PYTHON}" "${CHECKER}" "${WORK_DIR}" "${SAMPLES}" "${MODE}"
  RESULT_VARIABLE rc)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "the GUI result check failed (see above; files in ${WORK_DIR})")
endif()
