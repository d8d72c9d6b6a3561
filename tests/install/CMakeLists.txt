# The installed copy and the Debian package, run from outside the build and source trees.
add_test(NAME install.prefix_moved
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_copy.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/install-tests/prefix)
add_test(NAME install.debian_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_copy.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/install-tests/deb --deb)
# Both read the whole build's install tree; one at a time.
set_tests_properties(install.prefix_moved install.debian_package PROPERTIES
                     RESOURCE_LOCK install_tree TIMEOUT 600)
