kicklab_add_test(kicklab_replay_tests
  SOURCES sync_model_test.cpp
  LIBS kicklab_replay)
