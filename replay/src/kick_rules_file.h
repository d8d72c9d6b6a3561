#pragma once
// Internal: the shipped kick-event rule table (logparsing types stay out of replay's headers).

#include "kicklab/core/result.h"
#include "kicklab/log/kick_rules.h"
#include "kicklab/replay/presets.h"

namespace kicklab::replay {

/// dataDir()/kick_rules.json.
inline core::Result<log::KickRules> loadKickRules() {
  return log::KickRules::load(dataDir() / "kick_rules.json");
}

}  // namespace kicklab::replay
