# replay: the one headless CLI, main plus one file per subcommand over the libraries.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(replay
  src/main.cpp
  src/calibrate_command.cpp
  src/db_command.cpp
  src/decide_command.cpp
  src/demo_command.cpp
  src/experiment_command.cpp
  src/frame_command.cpp
  src/import_command.cpp
  src/inspect_command.cpp
  src/labels_command.cpp
  src/report_command.cpp
  src/run_command.cpp
  src/suggest_command.cpp
  src/sync_command.cpp
)
target_link_libraries(replay PRIVATE kicklab_config kicklab_pipeline kicklab_labels kicklab_report
                                     kicklab_experiments kicklab_demo kicklab_suggest
                                     kicklab_logparsing kicklab_media kicklab_db
                                     nlohmann_json::nlohmann_json CLI11::CLI11)
kicklab_configure_target(replay)
