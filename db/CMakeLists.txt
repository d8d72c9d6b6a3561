find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
find_package(nlohmann_json REQUIRED)

add_library(kicklab_db
  src/annotations.cpp
  src/changes.cpp
  src/copy.cpp
  src/database.cpp
  src/open_postgres.cpp
  src/open_sqlite.cpp
  src/pg_connection.cpp
  src/records.cpp
  src/schema.cpp
  src/sqlite_connection.cpp
  src/suggestions.cpp
)
target_include_directories(kicklab_db PUBLIC include)
target_link_libraries(kicklab_db PUBLIC kicklab_base
  PRIVATE SQLite::SQLite3 PkgConfig::LIBPQ nlohmann_json::nlohmann_json)
kicklab_configure_target(kicklab_db)
