#pragma once
// Decision presets and field geometries as data files (JSON), see data/presets and data/fields.

#include <filesystem>
#include <string>
#include <vector>

#include "kicklab/config/data_dir.h"
#include "kicklab/core/decision.h"
#include "kicklab/core/field.h"
#include "kicklab/core/result.h"

namespace kicklab::config {

/// Loads a preset: `nameOrPath` is a file path when it contains '/' or ends in ".json", else
/// the name of a preset in dataDir()/presets. Errors name the file and the offending key.
core::Result<core::DecisionParams> loadPreset(const std::string& nameOrPath);
/// Parses preset JSON text; `source` names it in error messages.
core::Result<core::DecisionParams> parsePreset(const std::string& json, const std::string& source);
/// The names of the presets in dataDir()/presets, sorted.
std::vector<std::string> presetNames();

/// Loads a field geometry by name (dataDir()/fields/NAME.json) or path.
core::Result<core::FieldGeometry> loadField(const std::string& nameOrPath);
core::Result<core::FieldGeometry> parseField(const std::string& json, const std::string& source);

}  // namespace kicklab::config
