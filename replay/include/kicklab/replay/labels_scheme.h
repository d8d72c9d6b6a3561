#pragma once
// Label schemes as data files: dataDir()/label_schemes/NAME.json =
// {"name", "description", "labels": [{"key", "group": basis|situation|result, "text", "hotkey",
// "order"}]}. The default scheme is "default15" (DESIGN.md §6); "labels2018" has 17 labels.

#include <string>

#include "kicklab/core/result.h"
#include "kicklab/db/database.h"

namespace kicklab::replay {

inline constexpr const char* kDefaultLabelScheme = "default15";

/// Parses scheme JSON; `source` names it in errors. Keys must be unique and non-empty.
core::Result<db::LabelScheme> parseLabelScheme(const std::string& json, const std::string& source);
/// Loads a scheme by name (dataDir()/label_schemes/NAME.json) or by path (contains '/' or ends
/// in ".json").
core::Result<db::LabelScheme> loadLabelScheme(const std::string& nameOrPath);
/// The scheme `name` as stored in `db`; when absent, loads it from the data folder and stores it.
core::Result<db::LabelScheme> ensureLabelScheme(db::Database& db, const std::string& name);

}  // namespace kicklab::replay
