#pragma once
// Label schemes as data files: dataDir()/label_schemes/NAME.json =
// {"name", "description", "labels": [{"key", "group": basis|situation|result, "text", "hotkey",
// "order"}]}. The default scheme is "default15" (DESIGN.md §6); "labels2018" has 17 labels.

#include <string>

#include "kicklab/config/defaults.h"
#include "kicklab/core/result.h"
#include "kicklab/db/database.h"

namespace kicklab::labels {

/// Parses scheme JSON; `source` names it in errors ("<source>: labels[2]: key: empty"). Keys
/// must be unique and non-empty; labels come out sorted by their order.
core::Result<db::LabelScheme> parseLabelScheme(const std::string& json, const std::string& source);
/// Loads a scheme by name (dataDir()/label_schemes/NAME.json) or by path (contains '/' or ends
/// in ".json").
core::Result<db::LabelScheme> loadLabelScheme(const std::string& nameOrPath);
/// The scheme as `db` stores it, brought up to date with its file (by name: the shipped
/// dataDir()/label_schemes/NAME.json; or a path): labels the file adds are stored, the group,
/// text, hotkey and order of the others follow the file, none is removed (annotations keep their
/// labels). Nothing is written when the database already agrees. A name without a shipped file
/// is used as stored. Errors: neither has it; the file does not parse; the database cannot be
/// written.
core::Result<db::LabelScheme> ensureLabelScheme(db::Database& db, const std::string& nameOrPath);

}  // namespace kicklab::labels
