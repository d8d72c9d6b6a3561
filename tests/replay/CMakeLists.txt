find_package(Qt5 5.15 REQUIRED COMPONENTS Gui)

# kicklab_replay's tests: add new test files to the list below.
set(KICKLAB_REPLAY_TEST_SOURCES
  demo_game_test.cpp
  discover_test.cpp
  experiment_test.cpp
  grid_potential_file_test.cpp
  presets_test.cpp
  score_time_test.cpp
  sync_model_test.cpp
)
kicklab_add_test(kicklab_replay_tests
  SOURCES ${KICKLAB_REPLAY_TEST_SOURCES}
  LIBS kicklab_replay kicklab_logparsing kicklab_db kicklab_video Qt5::Gui)

# Label import/export, statistics and the Table 4.1 report.
kicklab_add_test(kicklab_report_tests
  SOURCES labels_io_test.cpp labels_tool_test.cpp report_test.cpp stats_test.cpp
  LIBS kicklab_replay kicklab_db kicklab_logparsing)
# Shares the database fixtures of tests/db and the test behavior of tests/logparsing (to write the
# robot log the labeling-tool fixture labels); runs the real `replay` binary for bad inputs.
target_include_directories(kicklab_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/db
                                                        ${PROJECT_SOURCE_DIR}/tests/logparsing)
target_compile_definitions(kicklab_report_tests PRIVATE
  KICKLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  KICKLAB_REPLAY_EXE="$<TARGET_FILE:replay>")
add_dependencies(kicklab_report_tests replay)

# The chaptered demo's `replay frame` test runs the CLI itself.
if(TARGET replay)
  add_dependencies(kicklab_replay_tests replay)
  target_compile_definitions(kicklab_replay_tests PRIVATE KICKLAB_REPLAY_EXE="$<TARGET_FILE:replay>")
endif()

# libFuzzer targets (clang only; not part of ctest): label JSON and CSV import, presets, field
# geometry and grid potential files.
kicklab_add_fuzz(kicklab_labels_json_fuzz SOURCES labels_json_fuzz.cpp LIBS kicklab_replay)
kicklab_add_fuzz(kicklab_labels_csv_fuzz SOURCES labels_csv_fuzz.cpp LIBS kicklab_replay)
kicklab_add_fuzz(kicklab_presets_fuzz SOURCES presets_fuzz.cpp LIBS kicklab_replay)
kicklab_add_fuzz(kicklab_field_files_fuzz SOURCES field_files_fuzz.cpp LIBS kicklab_replay)
