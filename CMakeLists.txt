cmake_minimum_required(VERSION 3.25)
project(KickLab VERSION 0.1.0 LANGUAGES CXX)

option(KICKLAB_WERROR "Treat compiler warnings as errors" OFF)
option(KICKLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KICKLAB_BUILD_APP "Build the Qt labeling app" ON)
option(KICKLAB_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(KICKLAB_BUILD_TESTS "Build the test suite (ctest)" ON)
option(KICKLAB_UNITY_BUILD "Compile each target as unity sources of up to 8 files (faster cold builds)" ON)
option(KICKLAB_FUZZ "Build the libFuzzer targets (clang only; instruments every KickLab library)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(KICKLAB_CCACHE ccache)
if(KICKLAB_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${KICKLAB_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(KickLabTarget)

# Data files (field geometries, kick presets, kick rules, label schemes) are read at run time
# from $KICKLAB_DATA_DIR or from share/kicklab beside the executable (data_dir.h). The build
# tree gets that folder as a link to data/, so built and installed executables find it alike;
# tests are pointed at the source's data/ directly.
set(KICKLAB_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${KICKLAB_DATA_DIR} ${CMAKE_BINARY_DIR}/share/kicklab SYMBOLIC)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(base)
add_subdirectory(core)
add_subdirectory(logparsing)
add_subdirectory(video)
add_subdirectory(db)
add_subdirectory(config)
add_subdirectory(render)
add_subdirectory(pipeline)
add_subdirectory(labels)
add_subdirectory(report)
add_subdirectory(suggest)
add_subdirectory(experiments)
add_subdirectory(demo)
add_subdirectory(replay)
if(KICKLAB_BUILD_APP)
  add_subdirectory(app)
endif()
if(KICKLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(KICKLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(KickLabInstall)
