#include "kicklab/replay/presets.h"

#include <algorithm>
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

core::Algorithm parseAlgorithm(const std::string& s, const std::string& source) {
  if (s == "simulation") return core::Algorithm::Simulation;
  if (s == "turn_strategy") return core::Algorithm::TurnStrategy;
  if (s == "legacy") return core::Algorithm::Legacy;
  throw std::invalid_argument(source + ": algorithm: unknown value '" + s +
                              "' (simulation, turn_strategy, legacy)");
}

}  // namespace

fs::path dataDir() {
  if (const char* env = std::getenv("KICKLAB_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return KICKLAB_DEFAULT_DATA_DIR;
}

core::Result<core::DecisionParams> parsePreset(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    if (!j.is_object()) return Error{source + ": a preset must be a JSON object"};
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
      p.turn.particles = get<int>(*t, "particles", p.turn.particles);
      p.turn.iterations = get<int>(*t, "iterations", p.turn.iterations);
      p.turn.jitter = core::degToRad(get<double>(*t, "jitter_deg", core::radToDeg(p.turn.jitter)));
      p.turn.executeThreshold = core::degToRad(
          get<double>(*t, "execute_threshold_deg", core::radToDeg(p.turn.executeThreshold)));
    }
    if (p.rollingResistance <= 0) return Error{source + ": rolling_resistance must be > 0"};
    if (p.samples < 1 || p.samples > 100000) return Error{source + ": samples must be 1..100000"};
    if (p.turn.particles < 1 || p.turn.iterations < 0)
      return Error{source + ": turn: particles must be >= 1 and iterations >= 0"};
    const auto kicks = j.find("kicks");
    if (kicks == j.end() || !kicks->is_array() || kicks->empty())
      return Error{source + ": kicks: need a non-empty array"};
    for (size_t i = 0; i < kicks->size(); ++i) {
      const json& k = (*kicks)[i];
      const std::string where = source + ": kicks[" + std::to_string(i) + "]";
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
      if (a.speed < 0 || a.speedStd < 0 || a.angleStd < 0)
        return Error{where + ": speed, speed_std and angle_std_deg must be >= 0"};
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
