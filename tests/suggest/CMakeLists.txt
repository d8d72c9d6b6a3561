# kicklab_suggest: the rules on hand-built evidence, the clock pairing, the rules file; the
# whole of `replay suggest` runs through the real binary in tests/replay/suggest_cli_test.cpp.
find_package(nlohmann_json 3 REQUIRED)
kicklab_add_test(kicklab_suggest_tests
  SOURCES rules_engine_test.cpp rules_file_test.cpp calibration_test.cpp
  LIBS kicklab_suggest kicklab_config nlohmann_json::nlohmann_json)
target_include_directories(kicklab_suggest_tests PRIVATE ${PROJECT_SOURCE_DIR}/suggest/src)
