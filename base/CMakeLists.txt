# kicklab_base: the vocabulary shared by every library: the one Result/Error type, parallelFor, base64,
# well-formed UTF-8, whole-file content hashes, what lies beside the executable, a batch command's
# allocator setting, and the one way of reading an input file and of writing an output file.
add_library(kicklab_base
  src/base64.cpp
  src/batch_allocator.cpp
  src/beside_executable.cpp
  src/content_hash.cpp
  src/input_file.cpp
  src/output_file.cpp
)
target_include_directories(kicklab_base PUBLIC include)
# xxHash (Debian libxxhash-dev) for whole-file content hashes at memory speed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
target_link_libraries(kicklab_base PRIVATE PkgConfig::XXHASH)
kicklab_configure_target(kicklab_base)
