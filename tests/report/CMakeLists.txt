# kicklab_report: statistics and the Table 4.1 report in every format.
kicklab_add_test(kicklab_report_tests
  SOURCES report_test.cpp stats_test.cpp
  LIBS kicklab_report kicklab_labels kicklab_db)
# The database fixtures of tests/db and the thesis' labeled kicks of tests/labels.
target_include_directories(kicklab_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/db
                                                        ${PROJECT_SOURCE_DIR}/tests/labels)
