# kicklab_labels: label schemes and the label files: the labeling tool's JSON, CSV, import into
# and export from the database, and a robot log's kick runs as the tool shows them.
find_package(nlohmann_json 3 REQUIRED)

add_library(kicklab_labels
  src/csv.cpp
  src/export.cpp
  src/import.cpp
  src/json.cpp
  src/runs.cpp
  src/scheme.cpp
)
target_include_directories(kicklab_labels PUBLIC include)
target_link_libraries(kicklab_labels
  PUBLIC kicklab_core kicklab_db kicklab_config
  PRIVATE kicklab_logparsing kicklab_pipeline nlohmann_json::nlohmann_json)
kicklab_configure_target(kicklab_labels)
