# The app's tests: one GoogleTest binary with its own main (it needs a QApplication), run as one
# ctest entry so the demo game is generated once. Offscreen Qt platform.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test Widgets)
add_executable(app_tests
  test_main.cpp
  dialog_watch.cpp
  demo_fixture.cpp
  window_test.cpp
  models_test.cpp
  suggestions_test.cpp
  crash_test.cpp
  menu_test.cpp
  chapters_test.cpp
  log_track_test.cpp
  command_line_test.cpp
  media_test.cpp
  watchdog_test.cpp
  annotator_loop_test.cpp
)
target_link_libraries(app_tests PRIVATE kicklab_app kicklab_demo kicklab_render Qt5::Test kicklab_test_support)
# The hand-written NaoTH conformance logs of tests/logparsing.
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/logparsing)
target_compile_definitions(app_tests PRIVATE KICKLAB_DATA_DIR="${KICKLAB_DATA_DIR}"
                                             KICKLAB_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                             KICKLAB_APP_EXE="$<TARGET_FILE:kicklab>"
                                             KICKLAB_SCRIPTED_EXE="$<TARGET_FILE:kicklab-scripted>"
                                             KICKLAB_WATCHDOG_PROBE_EXE="$<TARGET_FILE:app_watchdog_probe>")
add_dependencies(app_tests kicklab kicklab-scripted app_watchdog_probe)
kicklab_configure_target(app_tests)
add_test(NAME app_tests COMMAND app_tests)
set_tests_properties(app_tests PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KICKLAB_DATA_DIR=${KICKLAB_DATA_DIR};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
  TIMEOUT 300)

# The tests that hang or leave a dialog open on purpose, for app_tests' Watchdog tests to run as
# a child process (issue 23); not registered with ctest.
add_executable(app_watchdog_probe test_main.cpp dialog_watch.cpp watchdog_probe_test.cpp)
target_link_libraries(app_watchdog_probe PRIVATE Qt5::Widgets kicklab_test_support)
kicklab_configure_target(app_watchdog_probe)

# The real binary under real X input (issue 13): its own Xvfb, xdotool; skipped (77) with a
# message when no X server can be started.
add_executable(app_real_input_tests
  real_input_main.cpp
  dialog_watch.cpp
  real_input_fixture.cpp
  real_input_test.cpp
  x_input.cpp
  demo_fixture.cpp
)
target_link_libraries(app_real_input_tests PRIVATE kicklab_app kicklab_demo kicklab_render Qt5::Test kicklab_test_support)
target_compile_definitions(app_real_input_tests PRIVATE KICKLAB_DATA_DIR="${KICKLAB_DATA_DIR}"
                                                        KICKLAB_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                                        KICKLAB_APP_EXE="$<TARGET_FILE:kicklab>"
                                                        KICKLAB_DEMO_FOLDER="demo-s7-0.5min-2019-v4-x")
add_dependencies(app_real_input_tests kicklab)
kicklab_configure_target(app_real_input_tests)
add_test(NAME app_real_input_tests COMMAND app_real_input_tests)
set_tests_properties(app_real_input_tests PROPERTIES
  ENVIRONMENT "KICKLAB_DATA_DIR=${KICKLAB_DATA_DIR};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
  SKIP_RETURN_CODE 77
  TIMEOUT 900)

# Live collaboration (issue 17): two sessions on one database of the suite's PostgreSQL server
# (fixture pg_server) or one SQLite file, and a private server halted and resumed. Offscreen.
add_executable(app_live_tests
  test_main.cpp
  dialog_watch.cpp
  demo_fixture.cpp
  live_test.cpp
)
target_link_libraries(app_live_tests PRIVATE kicklab_app kicklab_demo kicklab_render kicklab_test_pg
                                             Qt5::Test kicklab_test_support)
target_compile_definitions(app_live_tests PRIVATE KICKLAB_DATA_DIR="${KICKLAB_DATA_DIR}"
                                                  KICKLAB_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                                  KICKLAB_DEMO_FOLDER="demo-s7-0.5min-2019-v4-live"
                                                  KICKLAB_PG_TEST_SERVER="${KICKLAB_PG_TEST_SERVER}")
kicklab_configure_target(app_live_tests)
add_test(NAME app_live_tests COMMAND app_live_tests)
set_tests_properties(app_live_tests PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;KICKLAB_DATA_DIR=${KICKLAB_DATA_DIR};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
  FIXTURES_REQUIRED pg_server
  TIMEOUT 300)

# Issue 17 on the real binary under real X input: two kicklab instances on one database of the
# suite's PostgreSQL server, and one across a restart of a server of its own. Skipped (77) as
# app_real_input_tests is.
add_executable(app_live_input_tests
  real_input_main.cpp
  dialog_watch.cpp
  real_input_live_test.cpp
  x_input.cpp
  demo_fixture.cpp
)
target_link_libraries(app_live_input_tests PRIVATE kicklab_app kicklab_demo kicklab_render
                                                   kicklab_test_pg Qt5::Test kicklab_test_support)
target_compile_definitions(app_live_input_tests PRIVATE KICKLAB_DATA_DIR="${KICKLAB_DATA_DIR}"
                                                        KICKLAB_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                                        KICKLAB_APP_EXE="$<TARGET_FILE:kicklab>"
                                                        KICKLAB_DEMO_FOLDER="demo-s7-0.5min-2019-v4-live-x"
                                                        KICKLAB_PG_TEST_SERVER="${KICKLAB_PG_TEST_SERVER}")
add_dependencies(app_live_input_tests kicklab)
kicklab_configure_target(app_live_input_tests)
add_test(NAME app_live_input_tests COMMAND app_live_input_tests)
set_tests_properties(app_live_input_tests PROPERTIES
  ENVIRONMENT "KICKLAB_DATA_DIR=${KICKLAB_DATA_DIR};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
  FIXTURES_REQUIRED pg_server
  SKIP_RETURN_CODE 77
  TIMEOUT 600)

# The app's ctest entries are the longest (each runs many tests in one process): started first,
# so a parallel ctest does not end with one of them running alone (issue 23).
set_tests_properties(app_real_input_tests PROPERTIES COST 1000)
set_tests_properties(app_tests PROPERTIES COST 500)
set_tests_properties(app_live_tests app_live_input_tests PROPERTIES COST 300)

# The label panel's rule (issue 24) on the plain LabelSheet model: no widgets, no database.
kicklab_add_test(kicklab_label_sheet_tests SOURCES label_sheet_test.cpp LIBS kicklab_app)

# The annotator's loop on a laptop (issue 24): Xvfb at 1366x768 and at 1280x720 with openbox,
# in-process geometry checks and the real binary under xdotool; skipped (77) without them.
add_executable(app_laptop_tests
  laptop_main.cpp
  laptop_test.cpp
  dialog_watch.cpp
  x_input.cpp
  demo_fixture.cpp
)
target_link_libraries(app_laptop_tests PRIVATE kicklab_app kicklab_demo kicklab_render Qt5::Test kicklab_test_support)
target_compile_definitions(app_laptop_tests PRIVATE KICKLAB_DATA_DIR="${KICKLAB_DATA_DIR}"
                                                    KICKLAB_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                                    KICKLAB_APP_EXE="$<TARGET_FILE:kicklab>"
                                                    KICKLAB_SCRIPTED_EXE="$<TARGET_FILE:kicklab-scripted>"
                                                    KICKLAB_DEMO_FOLDER="demo-s7-2min-2019-v4-laptop"
                                                    KICKLAB_DEMO_MINUTES=2.0)
add_dependencies(app_laptop_tests kicklab kicklab-scripted)
kicklab_configure_target(app_laptop_tests)
foreach(screen 1366x768 1280x720)
  add_test(NAME app_laptop_tests_${screen} COMMAND app_laptop_tests --screen ${screen})
  set_tests_properties(app_laptop_tests_${screen} PROPERTIES
    ENVIRONMENT "KICKLAB_DATA_DIR=${KICKLAB_DATA_DIR};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp"
    SKIP_RETURN_CODE 77 TIMEOUT 300 COST 60 RESOURCE_LOCK app_laptop_demo)
endforeach()
