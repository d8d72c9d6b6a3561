# kicklab_base: the vocabulary shared by every library: the one Result/Error type, parallelFor,
# well-formed UTF-8, and the one way of reading an input file and of writing an output file.
add_library(kicklab_base
  src/input_file.cpp
  src/output_file.cpp
)
target_include_directories(kicklab_base PUBLIC include)
kicklab_configure_target(kicklab_base)
