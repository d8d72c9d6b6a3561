# One test binary per module; each links only its module, so the build proves the dependency graph.
foreach(module core logparsing video db config render pipeline labels report suggest experiments demo
               replay
               docs app install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    if(module STREQUAL "app" AND NOT KICKLAB_BUILD_APP)
      continue()
    endif()
    add_subdirectory(${module})
  endif()
endforeach()
