find_package(SQLite3 REQUIRED)

# Helper process for crash_safety_test (killed with SIGKILL while it writes labels).
add_executable(kicklab_db_label_writer label_writer.cpp)
target_link_libraries(kicklab_db_label_writer PRIVATE kicklab_db)
kicklab_configure_target(kicklab_db_label_writer)

kicklab_add_test(kicklab_db_tests POSTGRES
  SOURCES database_test.cpp schema_file_test.cpp crash_safety_test.cpp suggestions_test.cpp
          server_test.cpp
  LIBS kicklab_db kicklab_test_pg SQLite::SQLite3)
add_dependencies(kicklab_db_tests kicklab_db_label_writer)
target_compile_definitions(kicklab_db_tests
  PRIVATE KICKLAB_DB_LABEL_WRITER="$<TARGET_FILE:kicklab_db_label_writer>"
          KICKLAB_PG_TEST_SERVER="${KICKLAB_PG_TEST_SERVER}")
