# kicklab_config: where the data folder is and what is in it (kick presets, field geometries,
# grid potential files, the kick-event rule table) and the named defaults.
find_package(nlohmann_json 3 REQUIRED)

add_library(kicklab_config
  src/data_dir.cpp
  src/grid_potential_file.cpp
  src/presets.cpp
  src/suggestion_rules.cpp
)
target_include_directories(kicklab_config PUBLIC include)
target_link_libraries(kicklab_config
  PUBLIC kicklab_core kicklab_logparsing
  PRIVATE nlohmann_json::nlohmann_json)
kicklab_configure_target(kicklab_config)
