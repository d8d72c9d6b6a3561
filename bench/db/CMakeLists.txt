# Label store latency (db only) and report generation (report/ on top of labels/ and db/).
add_executable(kicklab_db_bench label_commit_bench.cpp)
target_link_libraries(kicklab_db_bench PRIVATE kicklab_db benchmark::benchmark)
kicklab_configure_target(kicklab_db_bench)

add_executable(kicklab_report_bench report_bench.cpp)
target_link_libraries(kicklab_report_bench PRIVATE kicklab_report kicklab_labels kicklab_db benchmark::benchmark)
kicklab_configure_target(kicklab_report_bench)
