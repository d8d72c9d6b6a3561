# What every test binary shares: an isolated process (own HOME, XDG folders, TMPDIR, working
# directory) and a watchdog that ends a test running past its bound (issue 23).
add_library(kicklab_test_support STATIC isolation.cpp watchdog.cpp)
target_include_directories(kicklab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kicklab_test_support PUBLIC GTest::gtest)
kicklab_configure_target(kicklab_test_support)

# The main of the plain test binaries (kicklab_add_test).
add_library(kicklab_test_main STATIC gtest_main.cpp)
target_link_libraries(kicklab_test_main PUBLIC kicklab_test_support)
kicklab_configure_target(kicklab_test_main)

# The isolation itself, under the same main as every plain test binary.
kicklab_add_test(kicklab_test_support_tests SOURCES isolation_test.cpp LIBS)
