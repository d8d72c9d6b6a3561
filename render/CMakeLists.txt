# kicklab_render: the only headless code that paints (Qt Gui): experiment figures, report charts
# and the demo video's frames. Qt types stay inside; headers take and give plain data.
find_package(Qt5 5.15 REQUIRED COMPONENTS Gui)

add_library(kicklab_render
  src/charts.cpp
  src/field_camera.cpp
  src/field_renderer.cpp
  src/offscreen_gui.cpp
  src/report_charts.cpp
)
target_include_directories(kicklab_render PUBLIC include)
target_link_libraries(kicklab_render PUBLIC kicklab_core PRIVATE Qt5::Gui)
kicklab_configure_target(kicklab_render)
