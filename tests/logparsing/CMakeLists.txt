kicklab_add_test(kicklab_logparsing_tests
  SOURCES log_reader_test.cpp behavior_fixture_test.cpp writer_roundtrip_test.cpp corruption_test.cpp kick_events_test.cpp gc_log_test.cpp
  LIBS kicklab_logparsing)
