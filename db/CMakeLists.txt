find_package(SQLite3 REQUIRED)

add_library(kicklab_db
  src/annotations.cpp
  src/database.cpp
  src/records.cpp
  src/schema.cpp
  src/suggestions.cpp
)
target_include_directories(kicklab_db PUBLIC include)
target_link_libraries(kicklab_db PUBLIC kicklab_base PRIVATE SQLite::SQLite3)
kicklab_configure_target(kicklab_db)
