# kicklab_app: the labeling UI's models, views and undo commands (a library so tests link it);
# kicklab: the thin executable. See docs/labeling-app.md.
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets)

add_library(kicklab_app STATIC
  src/annotation_model.cpp
  src/database_watch.cpp
  src/event_list_model.cpp
  src/field_view.cpp
  src/hotkey_focus.cpp
  src/label_commands.cpp
  src/label_panel.cpp
  src/label_sheet.cpp
  src/window_fit.cpp
  src/label_suggestions.cpp
  src/log_track.cpp
  src/main_window.cpp
  src/sample_decision.cpp
  src/session.cpp
  src/start_command_line.cpp
  src/sync_panel.cpp
  src/time_cursor.cpp
  src/timeline_view.cpp
  src/video_controller.cpp
  src/video_view.cpp
  src/video_worker.cpp
  src/workspace.cpp
  src/background_job.cpp
)
set_target_properties(kicklab_app PROPERTIES AUTOMOC ON)
target_include_directories(kicklab_app PUBLIC src)
target_link_libraries(kicklab_app
  PUBLIC Qt5::Core Qt5::Gui Qt5::Widgets kicklab_db kicklab_video kicklab_core kicklab_config
         kicklab_pipeline kicklab_labels kicklab_report kicklab_media_impl
  PRIVATE kicklab_logparsing)
kicklab_configure_target(kicklab_app)

add_executable(kicklab src/main.cpp)
target_link_libraries(kicklab PRIVATE kicklab_app)
kicklab_configure_target(kicklab)

# The same window with scripted runs for tests, benchmarks and screenshots; not installed.
if(KICKLAB_BUILD_TESTS OR KICKLAB_BUILD_BENCH)
  add_executable(kicklab-scripted scripted/main.cpp scripted/scripted_run.cpp)
  target_include_directories(kicklab-scripted PRIVATE scripted)
  target_link_libraries(kicklab-scripted PRIVATE kicklab_app)
  kicklab_configure_target(kicklab-scripted)
endif()
