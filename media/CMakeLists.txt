# kicklab_media: the interface to the parts that need FFmpeg or Qt Gui (media.h) and its loader.
# kicklab_media_impl: those parts behind the interface (in_process.h), for the module and for a
# program that links FFmpeg and Qt itself (the app).
# kicklab_media_module: kicklab-media.so in lib/kicklab/, loaded on first use, so that every other
# command starts without mapping FFmpeg or Qt (issue 28).
add_library(kicklab_media src/load.cpp)
# The types media.h passes are video/'s and render/'s headers; their code stays in the module.
target_include_directories(kicklab_media PUBLIC include
  $<TARGET_PROPERTY:kicklab_video,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:kicklab_render,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(kicklab_media PUBLIC kicklab_base kicklab_core PRIVATE ${CMAKE_DL_LIBS})
kicklab_configure_target(kicklab_media)

add_library(kicklab_media_impl
  src/in_process.cpp
  src/write_frame.cpp
)
target_include_directories(kicklab_media_impl PUBLIC include)
target_link_libraries(kicklab_media_impl PUBLIC kicklab_video kicklab_render kicklab_core)
kicklab_configure_target(kicklab_media_impl)

add_library(kicklab_media_module MODULE src/module.cpp)
set_target_properties(kicklab_media_module PROPERTIES
  OUTPUT_NAME kicklab-media
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/kicklab)
target_link_libraries(kicklab_media_module PRIVATE kicklab_media_impl)
kicklab_configure_target(kicklab_media_module)
# Whatever links the loader needs the module built.
add_dependencies(kicklab_media kicklab_media_module)
