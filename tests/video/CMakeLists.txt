kicklab_add_test(kicklab_video_tests
  SOURCES test_main.cpp clips.cpp encoder_test.cpp frame_index_test.cpp frame_reader_test.cpp whistle_test.cpp image_file_test.cpp recording_test.cpp video_check_test.cpp
  LIBS kicklab_video)

# libFuzzer target (clang only; not part of ctest): the frame index cache reader.
kicklab_add_fuzz(kicklab_frame_index_cache_fuzz SOURCES frame_index_cache_fuzz.cpp
                 LIBS kicklab_video)
