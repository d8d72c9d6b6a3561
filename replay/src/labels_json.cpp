// The labeling tool's JSON: per-log interval files and the merged archive.

#include <cmath>
#include <nlohmann/json.hpp>

#include "kicklab/replay/labels_io.h"

namespace kicklab::replay {

using core::Error;
using nlohmann::json;

namespace {

std::vector<std::string> stringList(const json& labels, const char* key, const std::string& where) {
  std::vector<std::string> out;
  const auto it = labels.find(key);
  if (it == labels.end() || it->is_null()) return out;
  if (!it->is_array()) throw std::invalid_argument(where + ": labels." + key + ": not an array");
  for (const json& v : *it) out.push_back(v.get<std::string>());
  return out;
}

double number(const json& obj, const char* key) {
  const auto it = obj.find(key);
  return it == obj.end() || it->is_null() ? 0.0 : it->get<double>();
}

LabeledInterval parseInterval(const json& j, const std::string& where) {
  if (!j.is_object()) throw std::invalid_argument(where + ": not an object");
  LabeledInterval i;
  i.type = j.value("type", "");
  i.begin = j.at("begin").get<std::int64_t>();
  i.end = j.value("end", i.begin);
  if (i.end < i.begin) throw std::invalid_argument(where + ": end before begin");
  if (const auto p = j.find("pose"); p != j.end() && p->is_object()) {
    i.poseX = number(*p, "x");
    i.poseY = number(*p, "y");
    i.poseR = number(*p, "r");
  }
  if (const auto b = j.find("ball"); b != j.end() && b->is_object()) {
    i.ballX = number(*b, "x");
    i.ballY = number(*b, "y");
  }
  if (const auto l = j.find("labels"); l != j.end() && l->is_object()) {
    i.basis = stringList(*l, "basisLabels", where);
    i.situation = stringList(*l, "situationLabels", where);
    i.result = stringList(*l, "resultLabels", where);
    i.comment = l->value("comment", "");
  }
  return i;
}

std::vector<LabeledInterval> parseIntervalArray(const json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("intervals")) {
    throw std::invalid_argument(where + ": expected {\"intervals\": [...]}");
  }
  const json& list = j.at("intervals");
  if (!list.is_array()) throw std::invalid_argument(where + ".intervals: not an array");
  std::vector<LabeledInterval> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    out.push_back(parseInterval(list[k], where + ".intervals[" + std::to_string(k) + "]"));
  }
  return out;
}

// Positions are written to 1 µm so that mm → m → mm is stable text.
double micro(double mm) {
  return std::round(mm * 1000.0) / 1000.0;
}

json intervalJson(const LabeledInterval& i) {
  return json{{"type", i.type},
              {"begin", i.begin},
              {"end", i.end},
              {"pose", {{"x", micro(i.poseX)}, {"y", micro(i.poseY)}, {"r", i.poseR}}},
              {"ball", {{"x", micro(i.ballX)}, {"y", micro(i.ballY)}}},
              {"labels",
               {{"basisLabels", i.basis},
                {"situationLabels", i.situation},
                {"resultLabels", i.result},
                {"comment", i.comment}}}};
}

json intervalsJson(const std::vector<LabeledInterval>& intervals) {
  json list = json::array();
  for (const auto& i : intervals) list.push_back(intervalJson(i));
  return json{{"intervals", list}};
}

}  // namespace

core::Result<std::vector<LabeledInterval>> parseIntervals(const std::string& text,
                                                          const std::string& source) {
  try {
    return parseIntervalArray(json::parse(text), source);
  } catch (const std::exception& e) {
    return Error{std::string(e.what()).starts_with(source) ? e.what() : source + ": " + e.what()};
  }
}

core::Result<LabelArchive> parseLabelArchive(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    if (!j.is_object()) return Error{source + ": a label archive must be a JSON object"};
    LabelArchive archive;
    for (const auto& [key, logs] : j.items()) {
      const std::string where = source + ": " + key;
      if (!logs.is_array()) return Error{where + ": expected an array of robot logs"};
      std::vector<RobotLogLabels>& out = archive[key];
      for (std::size_t k = 0; k < logs.size(); ++k) {
        const std::string at = where + "[" + std::to_string(k) + "]";
        if (!logs[k].is_object()) return Error{at + ": expected {annotator: {intervals}}"};
        RobotLogLabels log;
        for (const auto& [annotator, body] : logs[k].items()) {
          if (annotator.empty()) return Error{at + ": empty annotator name"};
          log[annotator] = parseIntervalArray(body, at + "." + annotator);
        }
        out.push_back(std::move(log));
      }
    }
    return archive;
  } catch (const std::exception& e) {
    return Error{std::string(e.what()).starts_with(source) ? e.what() : source + ": " + e.what()};
  }
}

std::string intervalsToJson(const std::vector<LabeledInterval>& intervals) {
  return intervalsJson(intervals).dump(2) + "\n";
}

std::string labelArchiveToJson(const LabelArchive& archive) {
  json j = json::object();
  for (const auto& [key, logs] : archive) {
    json list = json::array();
    for (const RobotLogLabels& log : logs) {
      json entry = json::object();
      for (const auto& [annotator, intervals] : log) entry[annotator] = intervalsJson(intervals);
      list.push_back(entry);
    }
    j[key] = list;
  }
  return j.dump(2) + "\n";
}

std::pair<std::string, int> splitGameKey(const std::string& key) {
  // Halves are 1..4 (two halves, two extra-time halves), one digit, optionally "half"/"h" before.
  const auto dash = key.rfind('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 == key.size()) return {key, 0};
  std::string suffix = key.substr(dash + 1);
  if (suffix.starts_with("half")) {
    suffix = suffix.substr(4);
  } else if (suffix.starts_with("h")) {
    suffix = suffix.substr(1);
  }
  if (suffix.size() != 1 || suffix[0] < '1' || suffix[0] > '4') return {key, 0};
  return {key.substr(0, dash), suffix[0] - '0'};
}

std::string gameKey(const std::string& name, int half) {
  return half == 0 ? name : name + "-" + std::to_string(half);
}

core::Result<GroupMapping> parseGroupMapping(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    return Error{"--group " + text + ": expected PATTERN=TAG, e.g. '*-GO-*=old'"};
  }
  return GroupMapping{text.substr(0, eq), text.substr(eq + 1)};
}

core::Result<LabelExportFormat> parseLabelExportFormat(const std::string& text) {
  if (text == "videologlabeling" || text == "json") return LabelExportFormat::kVideoLogLabeling;
  if (text == "csv") return LabelExportFormat::kCsv;
  return Error{"--format " + text + ": expected videologlabeling or csv"};
}

}  // namespace kicklab::replay
