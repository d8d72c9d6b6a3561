# kicklab_logparsing: NaoTH game.log reader/writer, behavior reconstruction, kick events,
# GameController log readers (DESIGN.md §3, §4).

find_package(Protobuf REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_subdirectory(proto)

add_library(kicklab_logparsing
  src/behavior.cpp
  src/behavior_writer.cpp
  src/enum_names.cpp
  src/gc_java_log.cpp
  src/gc_log.cpp
  src/gc_log_summary.cpp
  src/kick_events.cpp
  src/kick_rules.cpp
  src/log_analysis.cpp
  src/logged_state.cpp
  src/log_index.cpp
  src/log_problem.cpp
  src/log_reader.cpp
  src/log_summary.cpp
  src/log_writer.cpp
  src/naoth_conventions.cpp
  src/representations.cpp
)
target_include_directories(kicklab_logparsing PUBLIC include)
target_link_libraries(kicklab_logparsing PUBLIC kicklab_core
                      PRIVATE kicklab_logparsing_proto nlohmann_json::nlohmann_json yaml-cpp)
kicklab_configure_target(kicklab_logparsing)
