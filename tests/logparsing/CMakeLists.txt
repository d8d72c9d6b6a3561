kicklab_add_test(kicklab_logparsing_tests
  SOURCES log_reader_test.cpp behavior_fixture_test.cpp
  LIBS kicklab_logparsing)
