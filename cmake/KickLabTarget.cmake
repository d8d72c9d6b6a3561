# kicklab_configure_target(<target>): house warnings, optional -Werror and sanitizers.
# Unity sources (KICKLAB_UNITY_BUILD): a cold build parses the heavy headers (CLI11, Qt, Eigen,
# nlohmann-json, GoogleTest) once per batch of sources instead of once per source (issue 23).
function(kicklab_configure_target target)
  # Position-independent and hidden: the static libraries are linked into the media module as
  # well as into the executables (media/), and the module shows only its entry point.
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${KICKLAB_UNITY_BUILD}
                                             POSITION_INDEPENDENT_CODE ON
                                             CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(KICKLAB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(KICKLAB_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                              -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  # The fuzz build instruments every KickLab target for coverage, ASan and UBSan (UB aborts, so
  # that libFuzzer reports it as a crash with the input).
  if(KICKLAB_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                              -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# kicklab_add_test(<name> SOURCES ... LIBS ...): one GoogleTest binary, registered with ctest.
# Its main (tests/support) runs it in a private HOME/XDG/TMPDIR/working folder with a watchdog.
# POSTGRES: the tests need the suite's PostgreSQL server (tests/pg): ctest starts it first
# (fixture pg_server) and the binary gets its URI as KICKLAB_TEST_PG.
function(kicklab_add_test name)
  cmake_parse_arguments(ARG "POSTGRES" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} kicklab_test_main)
  # Tests run the code that loads the media module (media.h); it must be built first.
  add_dependencies(${name} kicklab_media_module)
  target_compile_definitions(${name} PRIVATE KICKLAB_DATA_DIR="${KICKLAB_DATA_DIR}"
                                             KICKLAB_BINARY_DIR="${CMAKE_BINARY_DIR}")
  kicklab_configure_target(${name})
  include(GoogleTest)
  if(ARG_POSTGRES)
    target_compile_definitions(${name} PRIVATE KICKLAB_TEST_PG="${KICKLAB_TEST_PG}"
                                               KICKLAB_TEST_PG_DIR="${KICKLAB_TEST_PG_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "KICKLAB_DATA_DIR=${KICKLAB_DATA_DIR}"
                                    FIXTURES_REQUIRED pg_server)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "KICKLAB_DATA_DIR=${KICKLAB_DATA_DIR}")
  endif()
endfunction()

# kicklab_add_fuzz(<name> SOURCES ... LIBS ...): one libFuzzer binary (clang with KICKLAB_FUZZ=ON
# only; not registered with ctest, scripts/test runs each briefly). Seeds: tests/fuzz-seeds/<name>.
function(kicklab_add_fuzz name)
  if(NOT (KICKLAB_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang"))
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  kicklab_configure_target(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE KICKLAB_DATA_DIR="${KICKLAB_DATA_DIR}")
endfunction()
