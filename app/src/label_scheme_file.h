#pragma once
// Label schemes as data files (data/label_schemes/NAME.json: {"name", "description", "labels":
// [{"key", "group", "text", "hotkey", "order"}]}) and making sure the database knows a scheme.

#include <string>

#include "kicklab/core/result.h"
#include "kicklab/db/records.h"

namespace kicklab::db {
class Database;
}

namespace kicklab::app {

/// Parses a scheme file's text; `source` names it in errors ("<source>: labels[2]: no key").
core::Result<db::LabelScheme> parseLabelScheme(const std::string& json, const std::string& source);

/// The scheme `name` from the database; when the database does not have it, loads
/// replay::dataDir()/label_schemes/NAME.json, stores it and returns the stored scheme.
core::Result<db::LabelScheme> ensureLabelScheme(db::Database& db, const std::string& name);

}  // namespace kicklab::app
