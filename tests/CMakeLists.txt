# The suite's own PostgreSQL server (tests/pg/pg_test_server.sh), started before the tests that
# need it and stopped after them. Its socket folder is under /tmp (reachable by the unprivileged
# user the server runs as under root), one per build folder.
string(MD5 _kicklab_pg_hash "${CMAKE_BINARY_DIR}")
string(SUBSTRING "${_kicklab_pg_hash}" 0 12 _kicklab_pg_hash)
set(KICKLAB_TEST_PG_DIR "/tmp/kicklab-pg-${_kicklab_pg_hash}")
set(KICKLAB_TEST_PG "postgresql:///kicklab?host=${KICKLAB_TEST_PG_DIR}&user=kicklab")
set(KICKLAB_PG_TEST_SERVER "${CMAKE_CURRENT_SOURCE_DIR}/pg/pg_test_server.sh")
add_test(NAME pg_server_start COMMAND ${KICKLAB_PG_TEST_SERVER} start ${KICKLAB_TEST_PG_DIR})
set_tests_properties(pg_server_start PROPERTIES FIXTURES_SETUP pg_server)
add_test(NAME pg_server_stop COMMAND ${KICKLAB_PG_TEST_SERVER} stop ${KICKLAB_TEST_PG_DIR})
set_tests_properties(pg_server_stop PROPERTIES FIXTURES_CLEANUP pg_server)
add_subdirectory(pg)

add_subdirectory(support)

# One test binary per module; each links only its module, so the build proves the dependency graph.
foreach(module base core logparsing video db config render pipeline labels report suggest experiments demo
               replay
               docs app install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    if(module STREQUAL "app" AND NOT KICKLAB_BUILD_APP)
      continue()
    endif()
    add_subdirectory(${module})
  endif()
endforeach()
