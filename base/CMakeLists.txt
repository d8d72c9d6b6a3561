# kicklab_base: header-only vocabulary shared by every library (the one Result/Error type).
add_library(kicklab_base INTERFACE)
target_include_directories(kicklab_base INTERFACE include)
