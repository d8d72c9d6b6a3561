# Google Benchmark for reconstruction/indexing, and the synthetic log generator used by
# index_vs_cat.sh. Not part of ctest.
add_executable(kicklab_logparsing_bench logparsing_bench.cpp)
target_link_libraries(kicklab_logparsing_bench PRIVATE kicklab_logparsing benchmark::benchmark)
kicklab_configure_target(kicklab_logparsing_bench)

add_executable(kicklab_loggen loggen.cpp)
target_link_libraries(kicklab_loggen PRIVATE kicklab_logparsing)
kicklab_configure_target(kicklab_loggen)

add_executable(kicklab_logindex logindex.cpp)
target_link_libraries(kicklab_logindex PRIVATE kicklab_logparsing)
kicklab_configure_target(kicklab_logindex)
