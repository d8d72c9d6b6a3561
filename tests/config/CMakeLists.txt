# kicklab_config: presets, field geometries and grid potential files.
kicklab_add_test(kicklab_config_tests
  SOURCES presets_test.cpp grid_potential_file_test.cpp
  LIBS kicklab_config)

# libFuzzer targets (clang only; not part of ctest): presets, field geometry and grid files.
kicklab_add_fuzz(kicklab_presets_fuzz SOURCES presets_fuzz.cpp LIBS kicklab_config)
kicklab_add_fuzz(kicklab_field_files_fuzz SOURCES field_files_fuzz.cpp LIBS kicklab_config)
