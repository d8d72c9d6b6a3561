add_library(kicklab_core
  src/action.cpp
  src/ball.cpp
  src/classify.cpp
  src/collision.cpp
  src/decision.cpp
  src/field.cpp
  src/legacy.cpp
  src/potential.cpp
  src/rng.cpp
  src/turn_strategy.cpp
  # src/sim/: the abstract 2D simulator (game halves for the demo, time to score for experiments)
  src/sim/game.cpp
  src/sim/kick_record.cpp
  src/sim/score_time.cpp
)
target_include_directories(kicklab_core PUBLIC include)
target_link_libraries(kicklab_core PUBLIC kicklab_base Eigen3::Eigen)
kicklab_configure_target(kicklab_core)
# Its Impl holds types of the file's anonymous namespace (-Wsubobject-linkage inside a unity source).
set_source_files_properties(src/sim/game.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
