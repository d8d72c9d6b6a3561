# The app's tests: one GoogleTest binary with its own main (it needs a QApplication), run as one
# ctest entry so the demo game is generated once. Offscreen Qt platform.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
add_executable(app_tests
  test_main.cpp
  demo_fixture.cpp
  window_test.cpp
  models_test.cpp
  crash_test.cpp
  menu_test.cpp
  chapters_test.cpp
)
target_link_libraries(app_tests PRIVATE kicklab_app Qt5::Test GTest::gtest)
target_compile_definitions(app_tests PRIVATE KICKLAB_DATA_DIR="${KICKLAB_DATA_DIR}"
                                             KICKLAB_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                             KICKLAB_APP_EXE="$<TARGET_FILE:kicklab>")
add_dependencies(app_tests kicklab)
kicklab_configure_target(app_tests)
add_test(NAME app_tests COMMAND app_tests)
set_tests_properties(app_tests PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KICKLAB_DATA_DIR=${KICKLAB_DATA_DIR};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
  TIMEOUT 300)
