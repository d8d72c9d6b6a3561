// libFuzzer target: any bytes as a GameController 3 YAML log must parse to events or one error
// without a crash, hang, leak or UB (issue 14). Seeds: tests/fuzz-seeds/kicklab_gc_yaml_fuzz.

#include <cstddef>
#include <cstdint>
#include <string>

#include "kicklab/log/gc_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto log = kicklab::log::parseGc3Log(text, "fuzz.yaml");
  if (log) {
    for (const auto& e : log->events) (void)kicklab::log::gcEventKindName(e.kind);
  }
  (void)kicklab::log::parseRfc3339(text);
  return 0;
}
