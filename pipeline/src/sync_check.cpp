#include "kicklab/pipeline/sync_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "kicklab/base/input_file.h"

namespace kicklab::pipeline {
namespace {

using nlohmann::json;

const json& member(const json& j, const char* key, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) throw std::invalid_argument(where + key + ": missing");
  return *it;
}

double number(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw std::invalid_argument(where + key + ": not a finite number");
  return v.get<double>();
}

std::string text(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (!v.is_string()) throw std::invalid_argument(where + key + ": not a string");
  return v.get<std::string>();
}

}  // namespace

core::Result<SyncTruth> loadSyncTruth(const std::string& path) {
  auto content = base::readInputFile(path, base::kConfigFileLimit, "truth file");
  if (!content) return core::Error{content.error()};
  SyncTruth t;
  t.file = path;
  try {
    const json j = json::parse(*content);
    if (!j.is_object()) return core::Error{path + ": not a JSON object"};
    t.game = text(j, "game", "");
    const json& robots = member(j, "robots", "");
    if (!robots.is_array()) return core::Error{path + ": robots: not an array"};
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const std::string where = "robots[" + std::to_string(i) + "].";
      if (!robots[i].is_object())
        return core::Error{path + ": robots[" + std::to_string(i) + "]: not an object"};
      SyncTruth::Robot r;
      r.log = text(robots[i], "log", where);
      const double n = number(robots[i], "number", where);
      if (n != std::floor(n) || n < 0 || n > 99)
        return core::Error{path + ": " + where + "number: not a player number"};
      r.number = static_cast<int>(n);
      r.offset = number(robots[i], "offset_s", where);
      r.drift = number(robots[i], "drift", where);
      if (std::abs(r.drift) > 0.01)
        return core::Error{path + ": " + where + "drift: more than 1 % (it is a fraction)"};
      t.robots.push_back(std::move(r));
    }
  } catch (const json::exception& e) {
    return core::Error{path + ": " + e.what()};
  } catch (const std::invalid_argument& e) {
    return core::Error{path + ": " + e.what()};
  }
  return t;
}

std::vector<SyncCheck> checkSync(const std::vector<RobotSync>& rows,
                                 const std::vector<SyncTruth>& truths,
                                 const std::map<std::int64_t, std::pair<double, double>>& spans) {
  std::vector<SyncCheck> out;
  for (const RobotSync& r : rows) {
    if (!r.result) continue;
    const auto span = spans.find(r.robotLogId);
    if (span == spans.end()) continue;
    for (const SyncTruth& t : truths) {
      if (t.game != r.gameName) continue;
      for (const SyncTruth::Robot& robot : t.robots) {
        const std::string tail = "/" + robot.log;
        if (!r.logPath.ends_with(tail) && r.logPath != robot.log) continue;
        SyncCheck c;
        c.game = r.gameName;
        c.log = r.logPath;
        c.robot = robot.number;
        for (const double s : {span->second.first, span->second.second}) {
          const double fitted = (1.0 + r.result->drift) * s + r.result->offset;
          const double truth = (1.0 + robot.drift) * s + robot.offset;
          c.errorMs = std::max(c.errorMs, std::abs(fitted - truth) * 1000.0);
        }
        c.uncertaintyMs = r.result->uncertainty * 1000.0;
        out.push_back(std::move(c));
      }
    }
  }
  return out;
}

std::string formatSyncChecks(const std::vector<SyncCheck>& checks) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-22s %5s %14s %8s %8s\n", "game", "robot", "true error ms",
                "± ms", "covered");
  out += line;
  int covered = 0;
  double worst = 0.0;
  for (const SyncCheck& c : checks) {
    std::snprintf(line, sizeof line, "%-22s %5d %14.1f %8.0f %8s\n", c.game.c_str(), c.robot,
                  c.errorMs, c.uncertaintyMs, c.covered() ? "yes" : "NO");
    out += line;
    covered += c.covered();
    worst = std::max(worst, c.errorMs);
  }
  std::snprintf(
      line, sizeof line,
      "± covered the true error for %d of %zu robot logs (%.0f %%); worst error %.1f ms\n", covered,
      checks.size(), checks.empty() ? 0.0 : 100.0 * covered / static_cast<double>(checks.size()),
      worst);
  return out + line;
}

}  // namespace kicklab::pipeline
