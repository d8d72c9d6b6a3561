# kicklab_base: the shared vocabulary.
kicklab_add_test(kicklab_base_tests
  SOURCES base64_test.cpp content_hash_test.cpp
  LIBS kicklab_base)
