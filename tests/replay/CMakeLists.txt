find_package(Qt5 5.15 REQUIRED COMPONENTS Gui)
kicklab_add_test(kicklab_replay_tests
  SOURCES sync_model_test.cpp demo_game_test.cpp
  LIBS kicklab_replay kicklab_db kicklab_video Qt5::Gui)
