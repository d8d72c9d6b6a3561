# The `replay` CLI through the real binary: every run is a child process whose exit code,
# stdout and stderr are checked, as a user sees them.
find_package(nlohmann_json 3 REQUIRED)
kicklab_add_test(kicklab_cli_tests
  SOURCES inspect_conformance_test.cpp bad_input_test.cpp reader_messages_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(kicklab_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/logparsing)
target_compile_definitions(kicklab_cli_tests PRIVATE KICKLAB_REPLAY="$<TARGET_FILE:replay>")
add_dependencies(kicklab_cli_tests replay)
