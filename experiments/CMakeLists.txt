# kicklab_experiments: the thesis' chapter-4 experiments (kick samples, turn strategies, the
# grounded field) behind `replay experiment`.
find_package(nlohmann_json 3 REQUIRED)

add_library(kicklab_experiments
  src/field.cpp
  src/runner.cpp
  src/samples.cpp
  src/strategies.cpp
)
target_include_directories(kicklab_experiments PUBLIC include)
target_link_libraries(kicklab_experiments
  PUBLIC kicklab_core kicklab_config
  PRIVATE kicklab_media nlohmann_json::nlohmann_json)
kicklab_configure_target(kicklab_experiments)
