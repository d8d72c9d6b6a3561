# kicklab_pipeline: game folder discovery and the sync model (import, sync and run end to end
# are tested through the real binary in tests/replay/).
kicklab_add_test(kicklab_pipeline_tests
  SOURCES discover_test.cpp media_test.cpp sync_model_test.cpp
  LIBS kicklab_pipeline)
