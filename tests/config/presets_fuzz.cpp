// libFuzzer target: any bytes as a decision preset (data/presets/*.json, `run --params`,
// `decide --preset`) or as suggestion rules (data/suggestion_rules.json, `suggest --rules`)
// must parse to checked values or one error, without a crash, leak or UB (issues 14, 16).
// Seeds: tests/fuzz-seeds/kicklab_presets_fuzz.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kicklab/config/presets.h"
#include "kicklab/config/suggestion_rules.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto p = kicklab::config::parsePreset(text, "fuzz_preset.json");
  // The documented ranges hold for every accepted preset.
  if (p && (p->samples < 1 || p->samples > 100000 || p->kicks.empty())) std::abort();
  const auto r = kicklab::config::parseSuggestionRules(text, "fuzz_rules.json");
  if (r && (r->moved.stillM > r->moved.movedM || r->confidentFrom < 0 || r->confidentFrom > 1))
    std::abort();
  return 0;
}
