# The `replay` CLI through the real binary: every run is a child process whose exit code,
# stdout and stderr are checked, as a user sees them.
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
kicklab_add_test(kicklab_replay_tests
  SOURCES inspect_conformance_test.cpp bad_input_test.cpp interrupted_work_test.cpp
          video_input_test.cpp reader_messages_test.cpp
  LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
target_include_directories(kicklab_replay_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/logparsing)
target_compile_definitions(kicklab_replay_tests PRIVATE KICKLAB_REPLAY="$<TARGET_FILE:replay>")
add_dependencies(kicklab_replay_tests replay)
# Each has a scratch() of its own folder: one unity source each.
set_source_files_properties(interrupted_work_test.cpp video_input_test.cpp reader_messages_test.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# Issue 14's database rules (create / existing / read-only, sync and run never replace stored
# results unasked): the binary runs, the db library reads back what it stored.
kicklab_add_test(kicklab_replay_db_rules_tests
  SOURCES db_rules_test.cpp media_cli_test.cpp suggest_cli_test.cpp java_gc_cli_test.cpp
          label_archive_cli_test.cpp sync_check_cli_test.cpp
          import_cli_test.cpp startup_cli_test.cpp
  LIBS kicklab_db nlohmann_json::nlohmann_json)
target_compile_definitions(kicklab_replay_db_rules_tests PRIVATE KICKLAB_REPLAY="$<TARGET_FILE:replay>"
                                                                 KICKLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(kicklab_replay_db_rules_tests replay)

# Issue 17: the same session on the suite's PostgreSQL server and on a file; replay db copy.
kicklab_add_test(kicklab_replay_server_tests POSTGRES
  SOURCES server_cli_test.cpp
  LIBS kicklab_test_pg)
target_compile_definitions(kicklab_replay_server_tests PRIVATE KICKLAB_REPLAY="$<TARGET_FILE:replay>")
add_dependencies(kicklab_replay_server_tests replay)
