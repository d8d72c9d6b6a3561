#include "kicklab/labels/scheme.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "kicklab/base/input_file.h"
#include "kicklab/config/presets.h"

namespace kicklab::labels {

using core::Error;
using nlohmann::json;

core::Result<db::LabelScheme> parseLabelScheme(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    if (!j.is_object()) return Error{source + ": a label scheme must be a JSON object"};
    db::LabelScheme s;
    s.name = j.at("name").get<std::string>();
    s.description = j.value("description", "");
    if (s.name.empty()) return Error{source + ": name: empty"};
    std::set<std::string> seen;
    int index = 0;
    for (const json& l : j.at("labels")) {
      const std::string where = source + ": labels[" + std::to_string(index) + "]";
      db::LabelDef d;
      d.key = l.at("key").get<std::string>();
      if (d.key.empty()) return Error{where + ": key: empty"};
      if (!seen.insert(d.key).second) return Error{where + ": duplicate key '" + d.key + "'"};
      auto group = db::parseLabelGroup(l.at("group").get<std::string>());
      if (!group) return Error{where + ": group: " + group.error()};
      d.group = *group;
      d.text = l.value("text", "");
      d.hotkey = l.value("hotkey", "");
      d.order = l.value("order", index);
      s.labels.push_back(std::move(d));
      ++index;
    }
    if (s.labels.empty()) return Error{source + ": labels: empty"};
    std::stable_sort(
        s.labels.begin(), s.labels.end(),
        [](const db::LabelDef& a, const db::LabelDef& b) { return a.order < b.order; });
    return s;
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  }
}

namespace {

bool isPath(const std::string& nameOrPath) {
  return nameOrPath.find('/') != std::string::npos || nameOrPath.ends_with(".json");
}

std::filesystem::path schemePath(const std::string& nameOrPath) {
  return isPath(nameOrPath) ? std::filesystem::path(nameOrPath)
                            : config::dataDir() / "label_schemes" / (nameOrPath + ".json");
}

// Every label of `file` is stored with the same group, text, hotkey and order.
bool storedAgrees(const db::LabelScheme& file, const db::LabelScheme& stored) {
  if (file.description != stored.description) return false;
  return std::all_of(file.labels.begin(), file.labels.end(), [&stored](const db::LabelDef& l) {
    return std::any_of(stored.labels.begin(), stored.labels.end(), [&l](const db::LabelDef& m) {
      return m.key == l.key && m.group == l.group && m.text == l.text && m.hotkey == l.hotkey &&
             m.order == l.order;
    });
  });
}

}  // namespace

core::Result<db::LabelScheme> loadLabelScheme(const std::string& nameOrPath) {
  const std::filesystem::path path = schemePath(nameOrPath);
  auto text = base::readInputFile(path, base::kConfigFileLimit, "label scheme");
  if (!text) return Error{text.error()};
  return parseLabelScheme(*text, path.string());
}

core::Result<db::LabelScheme> ensureLabelScheme(db::Database& db, const std::string& nameOrPath) {
  std::error_code ec;
  if (!isPath(nameOrPath) && !std::filesystem::exists(schemePath(nameOrPath), ec)) {
    auto stored = db.labelScheme(nameOrPath);
    if (!stored) return Error{stored.error()};
    if (stored->has_value()) return std::move(**stored);  // the user's own scheme, as stored
  }
  auto file = loadLabelScheme(nameOrPath);
  if (!file) return file;
  auto stored = db.labelScheme(file->name);
  if (!stored) return Error{stored.error()};
  if (stored->has_value() && storedAgrees(*file, **stored)) return std::move(**stored);
  if (auto id = db.upsertLabelScheme(*file); !id) return Error{id.error()};
  auto again = db.labelScheme(file->name);
  if (!again || !again->has_value()) {
    return Error{db.path() + ": label scheme " + file->name + " not readable after storing"};
  }
  return std::move(**again);
}

}  // namespace kicklab::labels
