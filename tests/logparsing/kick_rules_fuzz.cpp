// libFuzzer target: any bytes as a kick-rule table (data/kick_rules.json) must parse to rules or
// one error without a crash, leak or UB (issue 14).
// Seeds: tests/fuzz-seeds/kicklab_kick_rules_fuzz.

#include <cstddef>
#include <cstdint>
#include <string>

#include "kicklab/log/kick_rules.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)kicklab::log::KickRules::parse(text, "fuzz_rules.json");
  return 0;
}
