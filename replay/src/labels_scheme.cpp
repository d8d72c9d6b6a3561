#include "kicklab/replay/labels_scheme.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "kicklab/replay/presets.h"

namespace kicklab::replay {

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
    return s;
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  }
}

core::Result<db::LabelScheme> loadLabelScheme(const std::string& nameOrPath) {
  const std::filesystem::path path =
      nameOrPath.find('/') != std::string::npos || nameOrPath.ends_with(".json")
          ? std::filesystem::path(nameOrPath)
          : dataDir() / "label_schemes" / (nameOrPath + ".json");
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open label scheme"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseLabelScheme(text.str(), path.string());
}

core::Result<db::LabelScheme> ensureLabelScheme(db::Database& db, const std::string& name) {
  auto stored = db.labelScheme(name);
  if (!stored) return Error{stored.error()};
  if (stored->has_value()) return std::move(**stored);
  auto loaded = loadLabelScheme(name);
  if (!loaded) return loaded;
  if (auto id = db.upsertLabelScheme(*loaded); !id) return Error{id.error()};
  auto again = db.labelScheme(loaded->name);
  if (!again || !again->has_value()) return Error{db.path() + ": label scheme " + name + " lost"};
  return std::move(**again);
}

}  // namespace kicklab::replay
