// The labeling tool's JSON: per-log interval files and the merged archive.

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "kicklab/labels/io.h"

namespace kicklab::labels {

using core::Error;
using nlohmann::json;

namespace {

// The robot clock is FrameInfo.time, a u32 of ms; frame numbers are u32 too.
constexpr double kMaxSeconds = 4294967.295;
constexpr double kMaxFrame = 4294967295.0;
// Positions: a field is at most ~10 m long; anything past 1 km is not a position.
constexpr double kMaxMm = 1e6;
constexpr double kTwoPi = 6.283185307179586;

const std::set<std::string> kToolTypes = {"none",      "turn",      "kick_short",
                                          "kick_long", "kick_left", "kick_right"};
const std::set<std::string> kFrameTypes = {"turn", "kick_short", "kick_long", "sidekick_left",
                                           "sidekick_right"};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

// The value as JSON text for messages, cut to 40 characters.
std::string shown(const json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

void checkKeys(const json& obj, std::initializer_list<const char*> allowed,
               const std::string& where) {
  for (const auto& [key, value] : obj.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) fail(where, "unknown key '" + key + "'");
  }
}

std::vector<std::string> stringList(const json& labels, const char* key, const std::string& where) {
  std::vector<std::string> out;
  const auto it = labels.find(key);
  if (it == labels.end()) return out;
  if (!it->is_array()) {
    fail(where + ".labels." + key, "not an array of label keys (" + shown(*it) + ")");
  }
  for (std::size_t k = 0; k < it->size(); ++k) {
    const json& v = (*it)[k];
    if (!v.is_string()) {
      fail(where + ".labels." + key + "[" + std::to_string(k) + "]",
           "not a string (" + shown(v) + ")");
    }
    out.push_back(v.get<std::string>());
  }
  return out;
}

double finite(const json& obj, const char* key, double limit, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) return 0.0;
  if (!it->is_number()) fail(where + "." + key, "not a number (" + shown(*it) + ")");
  const double v = it->get<double>();
  if (!std::isfinite(v) || std::abs(v) > limit) {
    fail(where + "." + key, "out of range (" + it->dump() + ")");
  }
  return v;
}

LabeledInterval parseInterval(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, shown(j) + " is not an object {type, begin, end, ...}");
  checkKeys(j, {"type", "begin", "end", "pose", "ball", "labels"}, where);
  LabeledInterval i;
  const auto type = j.find("type");
  if (type == j.end()) fail(where + ".type", "missing");
  if (!type->is_string()) fail(where + ".type", "not a string (" + shown(*type) + ")");
  i.type = type->get<std::string>();
  const auto begin = j.find("begin");
  if (begin == j.end()) fail(where + ".begin", "missing");
  if (!begin->is_number()) fail(where + ".begin", "not a number (" + shown(*begin) + ")");
  i.begin = begin->get<double>();
  i.end = i.begin;
  if (const auto end = j.find("end"); end != j.end()) {
    if (!end->is_number()) fail(where + ".end", "not a number (" + shown(*end) + ")");
    i.end = end->get<double>();
  }
  if (!std::isfinite(i.begin) || i.begin < 0.0 || i.begin > kMaxFrame) {
    fail(where, "begin " + begin->dump() + " is not a time or frame of a robot log");
  }
  if (!std::isfinite(i.end) || i.end > kMaxFrame) {
    fail(where, "end " + j.at("end").dump() + " is not a time or frame of a robot log");
  }
  if (i.end < i.begin) fail(where, "end before begin");
  if (const auto p = j.find("pose"); p != j.end()) {
    if (!p->is_object()) fail(where + ".pose", shown(*p) + " is not an object {x, y, r}");
    checkKeys(*p, {"x", "y", "r"}, where + ".pose");
    i.poseX = finite(*p, "x", kMaxMm, where + ".pose");
    i.poseY = finite(*p, "y", kMaxMm, where + ".pose");
    i.poseR = finite(*p, "r", kTwoPi, where + ".pose");
  }
  if (const auto b = j.find("ball"); b != j.end()) {
    if (!b->is_object()) fail(where + ".ball", shown(*b) + " is not an object {x, y}");
    checkKeys(*b, {"x", "y"}, where + ".ball");
    i.ballX = finite(*b, "x", kMaxMm, where + ".ball");
    i.ballY = finite(*b, "y", kMaxMm, where + ".ball");
  }
  if (const auto l = j.find("labels"); l != j.end()) {
    if (!l->is_object()) fail(where + ".labels", shown(*l) + " is not an object");
    checkKeys(*l, {"basisLabels", "situationLabels", "resultLabels", "comment"}, where + ".labels");
    i.hasLabels = true;
    i.basis = stringList(*l, "basisLabels", where);
    i.situation = stringList(*l, "situationLabels", where);
    i.result = stringList(*l, "resultLabels", where);
    if (const auto c = l->find("comment"); c != l->end()) {
      if (!c->is_string()) fail(where + ".labels.comment", "not a string (" + shown(*c) + ")");
      i.comment = c->get<std::string>();
    }
  }
  return i;
}

// The unit rule of labels_io.h, then the names and ranges of that unit.
IntervalUnit decideUnit(const json& list, std::vector<LabeledInterval>& intervals,
                        const std::string& where) {
  std::string toolHint, frameHint;
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    const std::string at = where + ".intervals[" + std::to_string(k) + "]";
    const LabeledInterval& i = intervals[k];
    const bool fraction = list[k].at("begin").is_number_float() ||
                          (list[k].contains("end") && list[k].at("end").is_number_float());
    if (toolHint.empty() && fraction) toolHint = at + " has a time in seconds";
    if (toolHint.empty() && (i.type == "none" || i.type == "kick_left" || i.type == "kick_right"))
      toolHint = at + " has the labeling tool's type '" + i.type + "'";
    if (frameHint.empty() && (i.type == "sidekick_left" || i.type == "sidekick_right"))
      frameHint = at + " has KickLab's type '" + i.type + "' of frame-number files";
  }
  if (!toolHint.empty() && !frameHint.empty()) {
    fail(where, "mixes the labeling tool's format (" + toolHint + ") and KickLab's older one (" +
                    frameHint + ")");
  }
  const IntervalUnit unit = !toolHint.empty()    ? IntervalUnit::kSeconds
                            : !frameHint.empty() ? IntervalUnit::kFrames
                                                 : IntervalUnit::kUndecided;
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    const std::string at = where + ".intervals[" + std::to_string(k) + "]";
    const LabeledInterval& i = intervals[k];
    const std::set<std::string>& names = unit == IntervalUnit::kFrames ? kFrameTypes : kToolTypes;
    if (names.count(i.type) == 0 && kFrameTypes.count(i.type) == 0) {
      fail(at, "unknown type '" + i.type +
                   "' (the labeling tool's types: none, turn, kick_short, kick_long, kick_left, "
                   "kick_right)");
    }
    if (names.count(i.type) == 0) fail(at, "unknown type '" + i.type + "' in this format");
    if (unit == IntervalUnit::kSeconds && i.end > kMaxSeconds) {
      fail(at, "end " + list[k].at("end").dump() + " s is past the robot clock's 2^32 ms");
    }
    if (unit == IntervalUnit::kSeconds && i.begin > kMaxSeconds) {
      fail(at, "begin " + list[k].at("begin").dump() + " s is past the robot clock's 2^32 ms");
    }
  }
  return unit;
}

IntervalList parseIntervalArray(const json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("intervals")) {
    fail(where, "expected {\"intervals\": [...]}");
  }
  checkKeys(j, {"intervals"}, where);
  const json& list = j.at("intervals");
  if (!list.is_array()) fail(where + ".intervals", "not an array (" + shown(list) + ")");
  IntervalList out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    out.intervals.push_back(
        parseInterval(list[k], where + ".intervals[" + std::to_string(k) + "]"));
  }
  out.unit = decideUnit(list, out.intervals, where);
  return out;
}

// Positions are written to 1 µm so that mm → m → mm is stable text.
double micro(double mm) {
  return std::round(mm * 1000.0) / 1000.0;
}

json intervalJson(const LabeledInterval& i) {
  json labels = json::object();
  if (!i.basis.empty()) labels["basisLabels"] = i.basis;
  if (!i.situation.empty()) labels["situationLabels"] = i.situation;
  if (!i.result.empty()) labels["resultLabels"] = i.result;
  if (!i.comment.empty()) labels["comment"] = i.comment;
  return json{{"type", i.type},
              {"begin", i.begin},
              {"end", i.end},
              {"pose", {{"x", micro(i.poseX)}, {"y", micro(i.poseY)}, {"r", i.poseR}}},
              {"ball", {{"x", micro(i.ballX)}, {"y", micro(i.ballY)}}},
              {"labels", labels}};
}

json intervalsJson(const std::vector<LabeledInterval>& intervals) {
  json list = json::array();
  for (const auto& i : intervals) list.push_back(intervalJson(i));
  return json{{"intervals", list}};
}

std::string located(const std::exception& e, const std::string& source) {
  const std::string what = e.what();
  return what.starts_with(source) ? what : source + ": " + what;
}

}  // namespace

core::Result<IntervalList> parseIntervals(const std::string& text, const std::string& source) {
  try {
    return parseIntervalArray(json::parse(text), source);
  } catch (const std::exception& e) {
    return Error{located(e, source)};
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
    return Error{located(e, source)};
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
      for (const auto& [annotator, intervals] : log) {
        entry[annotator] = intervalsJson(intervals.intervals);
      }
      list.push_back(entry);
    }
    j[key] = list;
  }
  return j.dump(2) + "\n";
}

double toolSeconds(std::int64_t ms) {
  // mainExportKicks.py: FrameInfo.time / (1000.0 * 60), later * 60; kept for the same double.
  return static_cast<double>(ms) / (1000.0 * 60.0) * 60.0;
}

std::string toolTypeOfAction(const std::string& action) {
  if (action == "sidekick_left") return "kick_left";
  if (action == "sidekick_right") return "kick_right";
  if (kToolTypes.count(action) != 0 && action != "kick_left" && action != "kick_right") {
    return action;
  }
  return {};
}

std::string actionOfToolType(const std::string& type) {
  if (type == "kick_left") return "sidekick_left";
  if (type == "kick_right") return "sidekick_right";
  if (kToolTypes.count(type) != 0) return type;
  return {};
}

std::string toolGameKey(const std::string& name, int half) {
  return half == 0 ? name : name + "-half" + std::to_string(half);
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

}  // namespace kicklab::labels
