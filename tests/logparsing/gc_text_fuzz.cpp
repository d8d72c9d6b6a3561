// libFuzzer target: any bytes as an older (Java) GameController text log must parse to events or
// one error without a crash, hang, leak or UB (issue 14).
// Seeds: tests/fuzz-seeds/kicklab_gc_text_fuzz.

#include <cstddef>
#include <cstdint>
#include <string>

#include "kicklab/log/gc_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)kicklab::log::parseJavaGcLog(text, "fuzz.txt");
  return 0;
}
