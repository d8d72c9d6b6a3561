# Test helper: fresh databases on the suite's PostgreSQL server (see tests/CMakeLists.txt).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
add_library(kicklab_test_pg STATIC test_server_database.cpp)
target_include_directories(kicklab_test_pg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kicklab_test_pg PUBLIC GTest::gtest PRIVATE PkgConfig::LIBPQ)
target_compile_definitions(kicklab_test_pg PRIVATE KICKLAB_TEST_PG="${KICKLAB_TEST_PG}"
                                                   KICKLAB_TEST_PG_DIR="${KICKLAB_TEST_PG_DIR}")
kicklab_configure_target(kicklab_test_pg)
