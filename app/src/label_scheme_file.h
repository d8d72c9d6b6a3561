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

/// The scheme `name` as the database stores it, brought up to date with the shipped file
/// replay::dataDir()/label_schemes/NAME.json when there is one: labels the file adds are stored,
/// the group, text, hotkey and order of the others follow the file, none is removed (annotations
/// keep their labels). Nothing is written when the database already agrees. A scheme without a
/// file is used as stored. Errors: neither the database nor the data folder has it; the file
/// does not parse; the database cannot be written.
core::Result<db::LabelScheme> ensureLabelScheme(db::Database& db, const std::string& name);

}  // namespace kicklab::app
