kicklab_add_test(kicklab_core_tests
  SOURCES ball_test.cpp classify_test.cpp collision_test.cpp potential_test.cpp decision_test.cpp
          turn_strategy_test.cpp rng_test.cpp game_test.cpp
  LIBS kicklab_core)
