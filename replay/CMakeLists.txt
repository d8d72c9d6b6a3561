find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(kicklab_replay
  src/decision_report.cpp
  src/presets.cpp
)
target_include_directories(kicklab_replay PUBLIC include)
target_link_libraries(kicklab_replay PUBLIC kicklab_core nlohmann_json::nlohmann_json)
target_compile_definitions(kicklab_replay PRIVATE KICKLAB_DEFAULT_DATA_DIR="${KICKLAB_DATA_DIR}")
kicklab_configure_target(kicklab_replay)

add_executable(replay
  cli/main.cpp
  cli/decide_command.cpp
)
target_link_libraries(replay PRIVATE kicklab_replay CLI11::CLI11)
target_sources(replay PRIVATE cli/inspect_command.cpp)
target_link_libraries(replay PRIVATE kicklab_logparsing)
kicklab_configure_target(replay)
