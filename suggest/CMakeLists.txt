# kicklab_suggest: label suggestions from the evidence in the robot logs and the GameController
# log (`replay suggest`, issue 16); the rules are pure functions of the evidence.
find_package(nlohmann_json 3 REQUIRED)

add_library(kicklab_suggest
  src/calibrate.cpp
  src/game_clock.cpp
  src/gc_moments.cpp
  src/rules_engine.cpp
  src/suggest.cpp
)
target_include_directories(kicklab_suggest PUBLIC include)
target_link_libraries(kicklab_suggest
  PUBLIC kicklab_core kicklab_db kicklab_config
  PRIVATE kicklab_logparsing kicklab_pipeline nlohmann_json::nlohmann_json)
kicklab_configure_target(kicklab_suggest)
