kicklab_add_test(kicklab_logparsing_tests
  SOURCES log_reader_test.cpp behavior_fixture_test.cpp naoth_conformance_test.cpp writer_roundtrip_test.cpp corruption_test.cpp kick_events_test.cpp gc_log_test.cpp
          java_gc_fixture_test.cpp file_source_test.cpp
  LIBS kicklab_logparsing)
target_compile_definitions(kicklab_logparsing_tests
                           PRIVATE KICKLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# libFuzzer targets (clang only; not part of ctest): the log reader and the GameController log
# readers (YAML and text) and the kick-rule table.
kicklab_add_fuzz(kicklab_log_reader_fuzz SOURCES log_reader_fuzz.cpp LIBS kicklab_logparsing)
kicklab_add_fuzz(kicklab_gc_yaml_fuzz SOURCES gc_yaml_fuzz.cpp LIBS kicklab_logparsing)
kicklab_add_fuzz(kicklab_gc_text_fuzz SOURCES gc_text_fuzz.cpp LIBS kicklab_logparsing)
kicklab_add_fuzz(kicklab_kick_rules_fuzz SOURCES kick_rules_fuzz.cpp LIBS kicklab_logparsing)
