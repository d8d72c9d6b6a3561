#include "label_scheme_file.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kicklab/db/database.h"
#include "kicklab/replay/presets.h"

namespace kicklab::app {

core::Result<db::LabelScheme> parseLabelScheme(const std::string& json, const std::string& source) {
  const auto j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return core::Error{source + ": not a JSON object"};
  db::LabelScheme scheme;
  scheme.name = j.value("name", std::string());
  scheme.description = j.value("description", std::string());
  if (scheme.name.empty()) return core::Error{source + ": no \"name\""};
  if (!j.contains("labels") || !j["labels"].is_array())
    return core::Error{source + ": no \"labels\" array"};
  int i = 0;
  for (const auto& l : j["labels"]) {
    const std::string where = source + ": labels[" + std::to_string(i) + "]";
    if (!l.is_object() || !l.contains("key") || !l["key"].is_string())
      return core::Error{where + ": no key"};
    db::LabelDef def;
    def.key = l["key"].get<std::string>();
    auto group = db::parseLabelGroup(l.value("group", std::string()));
    if (!group) return core::Error{where + ": " + group.error()};
    def.group = *group;
    def.text = l.value("text", def.key);
    def.hotkey = l.value("hotkey", std::string());
    def.order = l.value("order", i);
    scheme.labels.push_back(std::move(def));
    ++i;
  }
  std::stable_sort(scheme.labels.begin(), scheme.labels.end(),
                   [](const db::LabelDef& a, const db::LabelDef& b) { return a.order < b.order; });
  return scheme;
}

namespace {

bool sameLabels(const db::LabelScheme& a, const db::LabelScheme& b) {
  if (a.description != b.description || a.labels.size() != b.labels.size()) return false;
  for (const auto& l : a.labels) {
    const auto it = std::find_if(b.labels.begin(), b.labels.end(),
                                 [&l](const db::LabelDef& m) { return m.key == l.key; });
    if (it == b.labels.end() || it->group != l.group || it->text != l.text ||
        it->hotkey != l.hotkey || it->order != l.order)
      return false;
  }
  return true;
}

}  // namespace

core::Result<db::LabelScheme> ensureLabelScheme(db::Database& db, const std::string& name) {
  auto stored = db.labelScheme(name);
  if (!stored) return core::Error{stored.error()};
  const auto file = replay::dataDir() / "label_schemes" / (name + ".json");
  std::ifstream in(file);
  if (!in) {
    if (stored->has_value()) return **stored;
    return core::Error{file.string() + ": label scheme '" + name + "' not found"};
  }
  std::stringstream text;
  text << in.rdbuf();
  auto scheme = parseLabelScheme(text.str(), file.string());
  if (!scheme) return scheme;
  if (stored->has_value() && sameLabels(*scheme, **stored)) return **stored;
  if (auto id = db.upsertLabelScheme(*scheme); !id) return core::Error{id.error()};
  auto again = db.labelScheme(scheme->name);
  if (!again || !again->has_value())
    return core::Error{db.path() + ": label scheme '" + name + "' not readable after storing"};
  return **again;
}

}  // namespace kicklab::app
