# kicklab_pipeline: the steps behind `replay import`, `sync` and `run`: game folders into the
# database, GameController events, video/log synchronisation, replayed kick decisions.
find_package(nlohmann_json 3 REQUIRED)

add_library(kicklab_pipeline
  src/decision_report.cpp
  src/gc_choice.cpp
  src/gc_events.cpp
  src/folder_reading.cpp
  src/import.cpp
  src/label_archive.cpp
  src/media.cpp
  src/replay_run.cpp
  src/sync.cpp
  src/sync_check.cpp
  src/sync_model.cpp
)
target_include_directories(kicklab_pipeline PUBLIC include)
target_link_libraries(kicklab_pipeline
  PUBLIC kicklab_core kicklab_db nlohmann_json::nlohmann_json
  PRIVATE kicklab_config kicklab_logparsing kicklab_media)
kicklab_configure_target(kicklab_pipeline)
