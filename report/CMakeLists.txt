# kicklab_report: the label report (Table 4.1 shares, Wilson intervals, Fisher tests, annotator
# agreement) and its Markdown, CSV, JSON and HTML forms.
find_package(nlohmann_json 3 REQUIRED)

add_library(kicklab_report
  src/format.cpp
  src/html.cpp
  src/stats.cpp
  src/suggestions.cpp
  src/table.cpp
)
target_include_directories(kicklab_report PUBLIC include)
target_link_libraries(kicklab_report
  PUBLIC kicklab_core kicklab_db
  PRIVATE kicklab_labels kicklab_media nlohmann_json::nlohmann_json)
kicklab_configure_target(kicklab_report)
