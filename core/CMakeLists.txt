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
)
target_include_directories(kicklab_core PUBLIC include)
# sim/: the thesis' abstract 2D simulator pieces (pure), included as "sim/<file>.h".
target_sources(kicklab_core PRIVATE sim/score_time.cpp)
target_include_directories(kicklab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kicklab_core PUBLIC Eigen3::Eigen)
kicklab_configure_target(kicklab_core)
