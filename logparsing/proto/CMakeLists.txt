# Our own .proto files with the NaoTH field numbers (DESIGN.md §3), compiled with Debian's protoc.
# Kept in its own directory so protoc's import root is this folder ("import \"common.proto\"").
add_library(kicklab_logparsing_proto STATIC common.proto representations.proto behavior.proto)
protobuf_generate(TARGET kicklab_logparsing_proto LANGUAGE cpp)
target_include_directories(kicklab_logparsing_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(kicklab_logparsing_proto PUBLIC protobuf::libprotobuf)
# protoc's .pb.cc files each define the same file-local tables: they cannot share a unity source.
set_target_properties(kicklab_logparsing_proto PROPERTIES UNITY_BUILD OFF)
