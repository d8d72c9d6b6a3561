#include "kicklab/replay/presets.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace kicklab::replay {
namespace fs = std::filesystem;
using core::Error;
using nlohmann::json;

namespace {

core::Result<std::string> readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open file"};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path resolve(const std::string& nameOrPath, const char* folder) {
  if (nameOrPath.find('/') != std::string::npos || nameOrPath.ends_with(".json")) return nameOrPath;
  return dataDir() / folder / (nameOrPath + ".json");
}

// Reads `key` of `obj` as T, or `fallback` when absent; throws json::exception on a wrong type.
template <typename T>
T get(const json& obj, const char* key, T fallback) {
  const auto it = obj.find(key);
  return it == obj.end() ? fallback : it->get<T>();
}

// Error text when `obj` has a key outside `known` (a misspelled key must not be ignored).
std::string unknownKey(const json& obj, std::initializer_list<const char*> known,
                       const std::string& where) {
  for (const auto& [key, value] : obj.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) {
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      return where + ": unknown key '" + key + "' (known: " + list + ")";
    }
  }
  return {};
}

// Error text when `v` is not finite or outside [lo, hi].
std::string outside(double v, double lo, double hi, const std::string& what) {
  if (std::isfinite(v) && v >= lo && v <= hi) return {};
  std::ostringstream o;
  o << what << " must be a finite number in [" << lo << ", " << hi << "], not " << v;
  return o.str();
}

core::Algorithm parseAlgorithm(const std::string& s, const std::string& source) {
  if (s == "simulation") return core::Algorithm::Simulation;
  if (s == "turn_strategy") return core::Algorithm::TurnStrategy;
  if (s == "legacy") return core::Algorithm::Legacy;
  throw std::invalid_argument(source + ": algorithm: unknown value '" + s +
                              "' (simulation, turn_strategy, legacy)");
}

}  // namespace

core::Result<core::DecisionParams> parsePreset(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    if (!j.is_object()) return Error{source + ": a preset must be a JSON object"};
    if (auto e = unknownKey(
            j,
            {"name", "description", "algorithm", "rolling_resistance", "samples", "t0", "t1",
             "min_goal_samples", "min_goal_likelihood", "averaging", "turn", "kicks"},
            source);
        !e.empty())
      return Error{e};
    core::DecisionParams p;
    p.name = get<std::string>(j, "name", fs::path(source).stem().string());
    p.algorithm = parseAlgorithm(get<std::string>(j, "algorithm", "simulation"), source);
    p.rollingResistance = get<double>(j, "rolling_resistance", p.rollingResistance);
    p.samples = get<int>(j, "samples", p.samples);
    p.t0 = get<double>(j, "t0", p.t0);
    p.t1 = get<double>(j, "t1", p.t1);
    p.minGoalSamples = get<int>(j, "min_goal_samples", p.minGoalSamples);
    p.minGoalLikelihood = get<double>(j, "min_goal_likelihood", p.minGoalLikelihood);
    const std::string averaging = get<std::string>(j, "averaging", "in_play");
    if (averaging == "all")
      p.averaging = core::Averaging::All;
    else if (averaging == "in_play")
      p.averaging = core::Averaging::InPlay;
    else
      return Error{source + ": averaging: unknown value '" + averaging + "' (all, in_play)"};
    if (const auto t = j.find("turn"); t != j.end()) {
      if (!t->is_object()) return Error{source + ": turn: must be an object"};
      if (auto e =
              unknownKey(*t, {"particles", "iterations", "jitter_deg", "execute_threshold_deg"},
                         source + ": turn");
          !e.empty())
        return Error{e};
      p.turn.particles = get<int>(*t, "particles", p.turn.particles);
      p.turn.iterations = get<int>(*t, "iterations", p.turn.iterations);
      p.turn.jitter = core::degToRad(get<double>(*t, "jitter_deg", core::radToDeg(p.turn.jitter)));
      p.turn.executeThreshold = core::degToRad(
          get<double>(*t, "execute_threshold_deg", core::radToDeg(p.turn.executeThreshold)));
    }
    for (const std::string& e :
         {p.rollingResistance > 0 ? outside(p.rollingResistance, 0, 1, "rolling_resistance")
                                  : std::string("rolling_resistance must be > 0"),
          outside(p.t0, 0, 1, "t0"), outside(p.t1, 0, 1, "t1"),
          outside(p.minGoalLikelihood, 0, 1, "min_goal_likelihood"),
          outside(core::radToDeg(p.turn.jitter), 0, 180, "turn: jitter_deg"),
          outside(core::radToDeg(p.turn.executeThreshold), 0, 180, "turn: execute_threshold_deg")})
      if (!e.empty()) return Error{source + ": " + e};
    if (p.samples < 1 || p.samples > 100000) return Error{source + ": samples must be 1..100000"};
    if (p.minGoalSamples < 0 || p.minGoalSamples > p.samples)
      return Error{source + ": min_goal_samples must be 0..samples"};
    if (p.turn.particles < 1 || p.turn.particles > 10000 || p.turn.iterations < 0 ||
        p.turn.iterations > 1000)
      return Error{source + ": turn: particles must be 1..10000 and iterations 0..1000"};
    const auto kicks = j.find("kicks");
    if (kicks == j.end() || !kicks->is_array() || kicks->empty())
      return Error{source + ": kicks: need a non-empty array"};
    for (size_t i = 0; i < kicks->size(); ++i) {
      const json& k = (*kicks)[i];
      const std::string where = source + ": kicks[" + std::to_string(i) + "]";
      if (!k.is_object()) return Error{where + ": must be an object"};
      if (auto e =
              unknownKey(k, {"type", "speed", "speed_std", "angle_deg", "angle_std_deg"}, where);
          !e.empty())
        return Error{e};
      const auto type = core::parseActionType(k.at("type").get<std::string>());
      if (!type || *type == core::ActionType::None || *type == core::ActionType::Turn)
        return Error{where +
                     ": type: not a kick (kick_short, kick_long, sidekick_left, "
                     "sidekick_right)"};
      core::KickAction a;
      a.type = *type;
      a.speed = k.at("speed").get<double>();
      a.speedStd = get<double>(k, "speed_std", 0.0);
      a.angle = core::degToRad(get<double>(k, "angle_deg", 0.0));
      a.angleStd = core::degToRad(get<double>(k, "angle_std_deg", 0.0));
      for (const std::string& e :
           {outside(a.speed, 0, 20, "speed"), outside(a.speedStd, 0, 10, "speed_std"),
            outside(core::radToDeg(a.angle), -360, 360, "angle_deg"),
            outside(core::radToDeg(a.angleStd), 0, 180, "angle_std_deg")})
        if (!e.empty()) return Error{where + ": " + e};
      p.kicks.push_back(a);
    }
    return p;
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  } catch (const std::invalid_argument& e) {
    return Error{e.what()};
  }
}

core::Result<core::DecisionParams> loadPreset(const std::string& nameOrPath) {
  const fs::path path = resolve(nameOrPath, "presets");
  auto text = readText(path);
  if (!text) {
    std::string known;
    for (const auto& n : presetNames()) known += (known.empty() ? "" : ", ") + n;
    return Error{text.error() + " (known presets: " + known + ")"};
  }
  return parsePreset(*text, path.string());
}

std::vector<std::string> presetNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dataDir() / "presets", ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

core::Result<core::FieldGeometry> parseField(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    core::FieldGeometry f;
    f.name = get<std::string>(j, "name", fs::path(source).stem().string());
    f.xOpponentGoal = j.at("x_opponent_goal").get<double>();
    f.ySideline = j.at("y_sideline").get<double>();
    f.goalHalfWidth = j.at("goal_half_width").get<double>();
    f.goalDepth = j.at("goal_depth").get<double>();
    f.postRadius = get<double>(j, "post_radius", f.postRadius);
    f.ballRadius = get<double>(j, "ball_radius", f.ballRadius);
    if (f.xOpponentGoal <= 0 || f.ySideline <= 0 || f.goalHalfWidth <= 0 ||
        f.goalHalfWidth >= f.ySideline || f.goalDepth <= 0)
      return Error{source + ": field dimensions must be positive, goal narrower than the field"};
    return f;
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  }
}

core::Result<core::FieldGeometry> loadField(const std::string& nameOrPath) {
  const fs::path path = resolve(nameOrPath, "fields");
  auto text = readText(path);
  if (!text) return Error{text.error()};
  return parseField(*text, path.string());
}

}  // namespace kicklab::replay
