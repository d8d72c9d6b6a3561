# kicklab_experiments: the chapter-4 experiments, and the time-to-score simulation they rest on.
kicklab_add_test(kicklab_experiments_tests
  SOURCES experiment_test.cpp score_time_test.cpp
  LIBS kicklab_experiments kicklab_config)
