# kicklab_labels: label files (the labeling tool's JSON, CSV) in and out of the database.
kicklab_add_test(kicklab_labels_tests
  SOURCES io_test.cpp tool_test.cpp
  LIBS kicklab_labels kicklab_pipeline kicklab_db kicklab_logparsing)
# Shares the database fixtures of tests/db and the test behavior of tests/logparsing (to write the
# robot log the labeling-tool fixture labels); runs the real `replay` binary for bad inputs.
target_include_directories(kicklab_labels_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/db
                                                        ${PROJECT_SOURCE_DIR}/tests/logparsing)
target_compile_definitions(kicklab_labels_tests PRIVATE
  KICKLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  KICKLAB_REPLAY_EXE="$<TARGET_FILE:replay>")
add_dependencies(kicklab_labels_tests replay)

# libFuzzer targets (clang only; not part of ctest): label JSON and CSV import.
kicklab_add_fuzz(kicklab_labels_json_fuzz SOURCES json_fuzz.cpp LIBS kicklab_labels)
kicklab_add_fuzz(kicklab_labels_csv_fuzz SOURCES csv_fuzz.cpp LIBS kicklab_labels)
