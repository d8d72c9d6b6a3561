#pragma once
// The shipped kick-event rule table (data/kick_rules.json) for import, sync, run and the labels'
// log runs.

#include "kicklab/config/presets.h"
#include "kicklab/core/result.h"
#include "kicklab/log/kick_rules.h"

namespace kicklab::config {

/// dataDir()/kick_rules.json.
inline core::Result<log::KickRules> loadKickRules() {
  return log::KickRules::load(dataDir() / "kick_rules.json");
}

}  // namespace kicklab::config
