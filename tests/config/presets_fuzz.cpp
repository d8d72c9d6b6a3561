// libFuzzer target: any bytes as a decision preset (data/presets/*.json, `run --params`,
// `decide --preset`) must parse to checked parameters or one error, without a crash, leak or UB
// (issue 14). Seeds: tests/fuzz-seeds/kicklab_presets_fuzz.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kicklab/config/presets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto p = kicklab::config::parsePreset(text, "fuzz_preset.json");
  // The documented ranges hold for every accepted preset.
  if (p && (p->samples < 1 || p->samples > 100000 || p->kicks.empty())) std::abort();
  return 0;
}
