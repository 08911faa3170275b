# Style checks that run with the other tests (and so in CI).
find_program(KAPPACVT_CLANG_FORMAT NAMES clang-format clang-format-14)
find_package(Python3 COMPONENTS Interpreter)
if(KAPPACVT_CLANG_FORMAT AND Python3_FOUND)
  # Every C++ file of the repository follows .clang-format.
  add_test(NAME Style.ClangFormat
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_format.py"
            "${KAPPACVT_CLANG_FORMAT}" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(Style.ClangFormat PROPERTIES LABELS style)
else()
  message(WARNING "clang-format not found: the Style.ClangFormat test is not added")
endif()
if(Python3_FOUND)
  # No Core function longer than the limit the house rules give.
  add_test(NAME Style.FunctionLength
    COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/Utilities/function_lengths.py"
            --limit 150 --root "${PROJECT_SOURCE_DIR}/Core/src")
  set_tests_properties(Style.FunctionLength PROPERTIES LABELS style)
endif()
if(Python3_FOUND)
  # Every "DESIGN §x" a comment cites is a heading of Documentation/DESIGN.md.
  add_test(NAME Style.DesignReferences
    COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/Utilities/check_design_refs.py")
  set_tests_properties(Style.DesignReferences PROPERTIES LABELS style
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endif()
