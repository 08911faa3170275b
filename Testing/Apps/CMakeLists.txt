# The kcvt command: exit codes, messages and outputs, on small generated files.
add_test(NAME CLI.kcvt
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_kcvt_cli.sh" "$<TARGET_FILE:kcvt>"
          "${CMAKE_CURRENT_BINARY_DIR}/cli")
set_tests_properties(CLI.kcvt PROPERTIES LABELS cli TIMEOUT 300)
