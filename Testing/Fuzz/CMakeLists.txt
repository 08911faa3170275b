# The readers' mutation fuzzer (DESIGN §17): kcvt's own code, in-process, one forked
# child per case.
add_executable(kcvt_fuzz kcvt_fuzz.cxx)
target_link_libraries(kcvt_fuzz PRIVATE kcvt_cli)
kcvt_sanitizer_defaults(kcvt_fuzz)
add_test(NAME Fuzz.Readers
  COMMAND kcvt_fuzz "${CMAKE_CURRENT_BINARY_DIR}/fuzz" --cases 3000 --seed 1 --jobs 2
          --timeout 5 --memory-mb 1024)
set_tests_properties(Fuzz.Readers PROPERTIES LABELS "fuzz;cli" TIMEOUT 600)
