# kicklab_video: frame-accurate FFmpeg access, audio/whistles, encoding. Stands alone (no core).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET
  libavformat libavcodec libswscale libavutil libswresample)
find_package(Threads REQUIRED)

add_library(kicklab_video
  src/av_handles.cpp
  src/video_info.cpp
  src/frame_index.cpp
  src/frame_index_cache.cpp
  src/recording.cpp
  src/chapters.cpp
  src/video_encoder.cpp
  src/libav_log.cpp
  src/frame_decoder.cpp
  src/frame_reader.cpp
  src/audio.cpp
  src/whistle_detector.cpp
  src/whistle_refine.cpp
  src/image_file.cpp
  src/video_check.cpp
)
target_include_directories(kicklab_video PUBLIC include)
target_link_libraries(kicklab_video PUBLIC kicklab_base PRIVATE PkgConfig::FFMPEG Threads::Threads)
kicklab_configure_target(kicklab_video)
# Its Impl holds types of the file's anonymous namespace (-Wsubobject-linkage inside a unity source).
set_source_files_properties(src/frame_reader.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
