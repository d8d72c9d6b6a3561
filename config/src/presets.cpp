#include "kicklab/config/presets.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "json_fields.h"

namespace kicklab::config {
namespace fs = std::filesystem;
using core::Error;
using nlohmann::json;

namespace {

fs::path resolve(const std::string& nameOrPath, const char* folder) {
  if (nameOrPath.find('/') != std::string::npos || nameOrPath.ends_with(".json")) return nameOrPath;
  return dataDir() / folder / (nameOrPath + ".json");
}

namespace jf = json_fields;
using jf::readText;
using jf::unknownKey;
using jf::withoutBom;

// Reads member `key` of `obj` (at key path `parent`), or `fallback` when absent; a wrong type or
// an out-of-range integer throws jf::JsonFieldError naming the key path.
double num(const json& obj, const char* key, double fallback, const std::string& parent = {}) {
  return jf::optional(obj, key, parent, fallback, jf::number);
}
int integer(const json& obj, const char* key, int fallback, const std::string& parent = {}) {
  return jf::optional(obj, key, parent, fallback, jf::integer);
}
std::string str(const json& obj, const char* key, const std::string& fallback,
                const std::string& parent = {}) {
  return jf::optional(obj, key, parent, fallback, jf::string);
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
    const json j = json::parse(withoutBom(text));
    if (!j.is_object()) return Error{source + ": a preset must be a JSON object"};
    if (auto e = unknownKey(
            j,
            {"name", "description", "algorithm", "rolling_resistance", "samples", "t0", "t1",
             "min_goal_samples", "min_goal_likelihood", "averaging", "turn", "kicks"},
            source);
        !e.empty())
      return Error{e};
    core::DecisionParams p;
    p.name = str(j, "name", fs::path(source).stem().string());
    (void)str(j, "description", "");
    p.algorithm = parseAlgorithm(str(j, "algorithm", "simulation"), source);
    p.rollingResistance = num(j, "rolling_resistance", p.rollingResistance);
    p.samples = integer(j, "samples", p.samples);
    p.t0 = num(j, "t0", p.t0);
    p.t1 = num(j, "t1", p.t1);
    p.minGoalSamples = integer(j, "min_goal_samples", p.minGoalSamples);
    p.minGoalLikelihood = num(j, "min_goal_likelihood", p.minGoalLikelihood);
    const std::string averaging = str(j, "averaging", "in_play");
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
      p.turn.particles = integer(*t, "particles", p.turn.particles, "turn");
      p.turn.iterations = integer(*t, "iterations", p.turn.iterations, "turn");
      p.turn.jitter = core::degToRad(num(*t, "jitter_deg", core::radToDeg(p.turn.jitter), "turn"));
      p.turn.executeThreshold = core::degToRad(
          num(*t, "execute_threshold_deg", core::radToDeg(p.turn.executeThreshold), "turn"));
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
      const std::string at = "kicks[" + std::to_string(i) + "]";
      const auto type = core::parseActionType(jf::required(k, "type", at, jf::string));
      if (!type || *type == core::ActionType::None || *type == core::ActionType::Turn)
        return Error{where +
                     ": type: not a kick (kick_short, kick_long, sidekick_left, "
                     "sidekick_right)"};
      core::KickAction a;
      a.type = *type;
      a.speed = jf::required(k, "speed", at, jf::number);
      a.speedStd = num(k, "speed_std", 0.0, at);
      a.angle = core::degToRad(num(k, "angle_deg", 0.0, at));
      a.angleStd = core::degToRad(num(k, "angle_std_deg", 0.0, at));
      for (const std::string& e :
           {outside(a.speed, 0, 20, "speed"), outside(a.speedStd, 0, 10, "speed_std"),
            outside(core::radToDeg(a.angle), -360, 360, "angle_deg"),
            outside(core::radToDeg(a.angleStd), 0, 180, "angle_std_deg")})
        if (!e.empty()) return Error{where + ": " + e};
      p.kicks.push_back(a);
    }
    return p;
  } catch (const jf::JsonFieldError& e) {
    return Error{source + ": " + e.what()};
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  } catch (const std::invalid_argument& e) {
    return Error{e.what()};
  }
}

core::Result<core::DecisionParams> loadPreset(const std::string& nameOrPath) {
  const fs::path path = resolve(nameOrPath, "presets");
  auto text = readText(path, "preset");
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
    const json j = json::parse(withoutBom(text));
    if (!j.is_object()) return Error{source + ": a field geometry must be a JSON object"};
    if (auto e = unknownKey(j,
                            {"name", "description", "x_opponent_goal", "y_sideline",
                             "goal_half_width", "goal_depth", "post_radius", "ball_radius"},
                            source);
        !e.empty())
      return Error{e};
    core::FieldGeometry f;
    f.name = str(j, "name", fs::path(source).stem().string());
    (void)str(j, "description", "");
    f.xOpponentGoal = jf::required(j, "x_opponent_goal", "", jf::number);
    f.ySideline = jf::required(j, "y_sideline", "", jf::number);
    f.goalHalfWidth = jf::required(j, "goal_half_width", "", jf::number);
    f.goalDepth = jf::required(j, "goal_depth", "", jf::number);
    f.postRadius = num(j, "post_radius", f.postRadius);
    f.ballRadius = num(j, "ball_radius", f.ballRadius);
    if (f.xOpponentGoal <= 0 || f.ySideline <= 0 || f.goalHalfWidth <= 0 ||
        f.goalHalfWidth >= f.ySideline || f.goalDepth <= 0)
      return Error{source + ": field dimensions must be positive, goal narrower than the field"};
    // A field is at most a few tens of metres; posts and ball a few centimetres.
    for (const std::string& e :
         {outside(f.xOpponentGoal, 0, 100, "x_opponent_goal"),
          outside(f.ySideline, 0, 100, "y_sideline"), outside(f.goalDepth, 0, 10, "goal_depth"),
          outside(f.postRadius, 0, 1, "post_radius"), outside(f.ballRadius, 0, 1, "ball_radius")})
      if (!e.empty()) return Error{source + ": " + e};
    return f;
  } catch (const jf::JsonFieldError& e) {
    return Error{source + ": " + e.what()};
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  }
}

core::Result<core::FieldGeometry> loadField(const std::string& nameOrPath) {
  const fs::path path = resolve(nameOrPath, "fields");
  auto text = readText(path, "field file");
  if (!text) return Error{text.error()};
  return parseField(*text, path.string());
}

}  // namespace kicklab::config
