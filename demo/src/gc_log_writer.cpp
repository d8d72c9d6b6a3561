#include "gc_log_writer.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

namespace kicklab::demo {
namespace {

using core::sim::GameState;

void timestamp(YAML::Emitter& out, double sinceStart) {
  const double secs = std::floor(std::max(0.0, sinceStart));
  out << YAML::Key << "timestamp" << YAML::Value << YAML::BeginMap << YAML::Key << "secs"
      << YAML::Value << static_cast<long long>(secs) << YAML::Key << "nanos" << YAML::Value
      << static_cast<long long>(std::llround((sinceStart - secs) * 1e9)) << YAML::EndMap;
}

void action(YAML::Emitter& out, double t, const std::string& type, const std::string& side = "") {
  out << YAML::BeginDoc << YAML::BeginMap;
  timestamp(out, t);
  out << YAML::Key << "entry" << YAML::Value << YAML::LocalTag("action") << YAML::BeginMap
      << YAML::Key << "source" << YAML::Value << "user" << YAML::Key << "action" << YAML::Value
      << YAML::BeginMap << YAML::Key << "type" << YAML::Value << type;
  if (!side.empty())
    out << YAML::Key << "args" << YAML::Value << YAML::BeginMap << YAML::Key << "side"
        << YAML::Value << side << YAML::EndMap;
  out << YAML::EndMap << YAML::EndMap << YAML::EndMap;
}

void gameState(YAML::Emitter& out, double t, GameState s, int homeScore, int awayScore) {
  out << YAML::BeginDoc << YAML::BeginMap;
  timestamp(out, t);
  out << YAML::Key << "entry" << YAML::Value << YAML::LocalTag("gameState") << YAML::BeginMap
      << YAML::Key << "phase" << YAML::Value << "firstHalf" << YAML::Key << "state" << YAML::Value
      << std::string(core::sim::gameStateName(s)) << YAML::Key << "teams" << YAML::Value
      << YAML::BeginMap << YAML::Key << "home" << YAML::Value << YAML::BeginMap << YAML::Key
      << "score" << YAML::Value << homeScore << YAML::EndMap << YAML::Key << "away" << YAML::Value
      << YAML::BeginMap << YAML::Key << "score" << YAML::Value << awayScore << YAML::EndMap
      << YAML::EndMap << YAML::EndMap << YAML::EndMap;
}

std::string actionFor(GameState s) {
  switch (s) {
    case GameState::Ready:
      return "waitForReady";
    case GameState::Set:
      return "waitForSetPlay";
    case GameState::Playing:
      return "freeSetPlay";
    case GameState::Finished:
      return "finishHalf";
    default:
      return "startGame";
  }
}

}  // namespace

core::Status writeGcLog(const std::filesystem::path& path, const core::sim::GameSimulator& game,
                        const GcLogClock& clock, const std::string& homeTeam,
                        const std::string& awayTeam) {
  YAML::Emitter out;
  out << YAML::BeginDoc << YAML::BeginMap;
  timestamp(out, 0.0);
  out << YAML::Key << "entry" << YAML::Value << YAML::LocalTag("metadata") << YAML::BeginMap
      << YAML::Key << "creator" << YAML::Value << "KickLab demo" << YAML::Key << "timestamp"
      << YAML::Value << clock.wallClockStart << YAML::Key << "version" << YAML::Value
      << "kicklab-demo" << YAML::Key << "teams" << YAML::Value << YAML::BeginMap << YAML::Key
      << "home" << YAML::Value << homeTeam << YAML::Key << "away" << YAML::Value << awayTeam
      << YAML::EndMap << YAML::EndMap << YAML::EndMap;

  // The log has what the operator entered, when it was entered: a whistled PLAYING or goal a
  // reaction time after the whistle (StateChange::gcTime, Goal::gcTime).
  const auto& goals = game.goals();
  size_t nextGoal = 0;
  int home = 0, away = 0;
  for (const auto& change : game.stateChanges()) {
    while (nextGoal < goals.size() && goals[nextGoal].gcTime <= change.gcTime + 1e-9) {
      const auto& g = goals[nextGoal++];
      action(out, g.gcTime - clock.startTime, "goal",
             g.scorer == core::sim::Team::Home ? "home" : "away");
      (g.scorer == core::sim::Team::Home ? home : away) += 1;
    }
    const double t = change.gcTime - clock.startTime;
    action(out, t, actionFor(change.state));
    gameState(out, t, change.state, home, away);
  }
  if (!out.good()) return core::Error{path.string() + ": YAML emitter: " + out.GetLastError()};
  std::ofstream file(path);
  file << out.c_str() << "\n";
  file.close();
  if (!file) return core::Error{path.string() + ": cannot write the GameController log"};
  return core::Ok{};
}

}  // namespace kicklab::demo
