# kicklab_demo: the synthetic match, read back with the readers a real game goes through; the
# chaptered demo's `replay frame` test runs the CLI itself.
kicklab_add_test(kicklab_demo_tests
  SOURCES demo_game_test.cpp
  LIBS kicklab_demo kicklab_render kicklab_config kicklab_pipeline kicklab_labels kicklab_logparsing kicklab_db
       kicklab_video)
add_dependencies(kicklab_demo_tests replay)
target_compile_definitions(kicklab_demo_tests PRIVATE KICKLAB_REPLAY_EXE="$<TARGET_FILE:replay>")
# One source whose fixture lives in its anonymous namespace: no unity source.
set_target_properties(kicklab_demo_tests PROPERTIES UNITY_BUILD OFF)
