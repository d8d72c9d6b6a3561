# kicklab_demo: the synthetic match behind `replay demo`: robot logs as NaoTH wrote them, the
# GameController log, the rendered video with whistles, and the ground truth.
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(kicklab_demo
  src/audio_track.cpp
  src/demo_game.cpp
  src/gc_log_writer.cpp
  src/java_gc_log_writer.cpp
  src/robot_log.cpp
)
target_include_directories(kicklab_demo PUBLIC include)
target_link_libraries(kicklab_demo
  PUBLIC kicklab_core
  PRIVATE kicklab_config kicklab_labels kicklab_media kicklab_logparsing
          nlohmann_json::nlohmann_json yaml-cpp)
kicklab_configure_target(kicklab_demo)
