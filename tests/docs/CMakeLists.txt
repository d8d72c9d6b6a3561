# Issue 15: the documentation is checked against the code and the real `replay` binary, so it
# cannot drift (schema version and tables, subcommands and options, README length, links).
find_package(SQLite3 REQUIRED)
kicklab_add_test(kicklab_docs_tests
  SOURCES docs_drift_test.cpp
  LIBS kicklab_db SQLite::SQLite3)
target_include_directories(kicklab_docs_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/replay)
target_compile_definitions(kicklab_docs_tests PRIVATE KICKLAB_REPLAY="$<TARGET_FILE:replay>"
                                                      KICKLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(kicklab_docs_tests replay)
# GCC 12's -Wmaybe-uninitialized misfires inside libstdc++'s <regex> when built with the
# sanitizers at -O2 (std::function in _State's move); the warning is about library code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(kicklab_docs_tests PRIVATE -Wno-maybe-uninitialized)
endif()
