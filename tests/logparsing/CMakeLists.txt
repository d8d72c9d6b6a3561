kicklab_add_test(kicklab_logparsing_tests
  SOURCES log_reader_test.cpp behavior_fixture_test.cpp naoth_conformance_test.cpp writer_roundtrip_test.cpp corruption_test.cpp kick_events_test.cpp gc_log_test.cpp
  LIBS kicklab_logparsing)

# libFuzzer target for the reader (clang only; not part of ctest).
if(KICKLAB_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(kicklab_log_reader_fuzz log_reader_fuzz.cpp)
  target_link_libraries(kicklab_log_reader_fuzz PRIVATE kicklab_logparsing)
  target_compile_options(kicklab_log_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(kicklab_log_reader_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  kicklab_configure_target(kicklab_log_reader_fuzz)
endif()
