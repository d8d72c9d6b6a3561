find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Qt5 REQUIRED COMPONENTS Gui)

add_library(kicklab_replay
  src/decision_report.cpp
  src/presets.cpp
  src/experiment_field.cpp
  src/experiment_plot.cpp
  src/experiment_runner.cpp
  src/experiment_samples.cpp
  src/experiment_strategies.cpp
  src/grid_potential_file.cpp
)
target_include_directories(kicklab_replay PUBLIC include)
target_link_libraries(kicklab_replay PUBLIC kicklab_core nlohmann_json::nlohmann_json)
target_link_libraries(kicklab_replay PRIVATE Qt5::Gui)
target_compile_definitions(kicklab_replay PRIVATE KICKLAB_DEFAULT_DATA_DIR="${KICKLAB_DATA_DIR}")
kicklab_configure_target(kicklab_replay)

add_executable(replay
  cli/main.cpp
  cli/decide_command.cpp
  cli/experiment_command.cpp
)
target_link_libraries(replay PRIVATE kicklab_replay CLI11::CLI11)
kicklab_configure_target(replay)
