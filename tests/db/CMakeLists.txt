find_package(SQLite3 REQUIRED)

kicklab_add_test(kicklab_db_tests
  SOURCES database_test.cpp schema_file_test.cpp
  LIBS kicklab_db SQLite::SQLite3)
