find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Qt5 5.15 REQUIRED COMPONENTS Gui)
find_package(yaml-cpp REQUIRED)

add_library(kicklab_replay
  src/data_dir.cpp
  src/decision_report.cpp
  src/gc_events.cpp
  src/import.cpp
  src/offscreen_gui.cpp
  src/presets.cpp
  src/replay_run.cpp
  src/sync.cpp
  src/sync_model.cpp
  src/demo/audio_track.cpp
  src/demo/demo_game.cpp
  src/demo/field_camera.cpp
  src/demo/field_renderer.cpp
  src/demo/gc_log_writer.cpp
  src/demo/robot_log.cpp
  src/experiment_field.cpp
  src/experiment_plot.cpp
  src/experiment_runner.cpp
  src/experiment_samples.cpp
  src/experiment_strategies.cpp
  src/grid_potential_file.cpp
  src/labels_csv.cpp
  src/labels_export.cpp
  src/labels_import.cpp
  src/labels_json.cpp
  src/labels_runs.cpp
  src/labels_scheme.cpp
  src/report_format.cpp
  src/report_html.cpp
  src/report_stats.cpp
  src/report_table.cpp
)
target_include_directories(kicklab_replay PUBLIC include)
target_link_libraries(kicklab_replay
  PUBLIC kicklab_core kicklab_db nlohmann_json::nlohmann_json
  PRIVATE Qt5::Gui kicklab_logparsing kicklab_video yaml-cpp)
kicklab_configure_target(kicklab_replay)

add_executable(replay
  cli/main.cpp
  cli/decide_command.cpp
  cli/demo_command.cpp
  cli/experiment_command.cpp
  cli/frame_command.cpp
  cli/import_command.cpp
  cli/inspect_command.cpp
  cli/labels_command.cpp
  cli/report_command.cpp
  cli/run_command.cpp
  cli/sync_command.cpp
)
target_link_libraries(replay PRIVATE kicklab_replay kicklab_logparsing kicklab_video kicklab_db
                                     CLI11::CLI11 Qt5::Gui)
kicklab_configure_target(replay)
