#include "gc_log_writer.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

namespace kicklab::demo {
namespace {

using core::sim::GameState;

void timestamp(YAML::Emitter& out, double sinceStart) {
  const double secs = std::floor(std::max(0.0, sinceStart));
  out << YAML::Key << "timestamp" << YAML::Value << YAML::BeginMap << YAML::Key << "secs"
      << YAML::Value << static_cast<long long>(secs) << YAML::Key << "nanos" << YAML::Value
      << static_cast<long long>(std::llround((sinceStart - secs) * 1e9)) << YAML::EndMap;
}

std::string sideName(core::sim::Team team) {
  return team == core::sim::Team::Home ? "home" : "away";
}

// An !action entry; `args` writes the action's argument map (GC3 VAction: {type, args}).
void action(YAML::Emitter& out, double t, const std::string& type,
            const std::function<void(YAML::Emitter&)>& args = {}) {
  out << YAML::BeginDoc << YAML::BeginMap;
  timestamp(out, t);
  out << YAML::Key << "entry" << YAML::Value << YAML::LocalTag("action") << YAML::BeginMap
      << YAML::Key << "source" << YAML::Value << "user" << YAML::Key << "action" << YAML::Value
      << YAML::BeginMap << YAML::Key << "type" << YAML::Value << type;
  if (args) {
    out << YAML::Key << "args" << YAML::Value << YAML::BeginMap;
    args(out);
    out << YAML::EndMap;
  }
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
  // reaction time after the whistle (StateChange::gcTime, Goal::gcTime), a set play or a foul
  // a reaction time after the referee's call, unless the operator missed it.
  struct Entry {
    double gcTime;
    std::function<void(YAML::Emitter&)> write;
  };
  std::vector<Entry> entries;
  int home = 0, away = 0;
  for (const auto& g : game.goals()) {
    const std::string side = sideName(g.scorer);
    entries.push_back({g.gcTime, [=](YAML::Emitter& e) {
                         action(e, g.gcTime - clock.startTime, "goal", [&](YAML::Emitter& a) {
                           a << YAML::Key << "side" << YAML::Value << side;
                         });
                       }});
  }
  for (const auto& change : game.stateChanges())
    entries.push_back({change.gcTime, [&, change](YAML::Emitter& e) {
                         const double t = change.gcTime - clock.startTime;
                         action(e, t, actionFor(change.state));
                         gameState(e, t, change.state, home, away);
                       }});
  // GC3 start_set_play.rs: StartSetPlay {side, setPlay}; the UI offers goal kick, kick-in and
  // corner kick per team (frontend/src/actions.js).
  for (const auto& c : game.setPlays()) {
    if (!c.entered) continue;
    entries.push_back(
        {c.gcTime, [=](YAML::Emitter& e) {
           action(e, c.gcTime - clock.startTime, "startSetPlay", [&](YAML::Emitter& a) {
             a << YAML::Key << "side" << YAML::Value << sideName(c.team) << YAML::Key << "setPlay"
               << YAML::Value << std::string(core::sim::setPlayName(c.kind));
           });
         }});
  }
  // A pushing foul is one click: penalize with call "foul", which penalizes the player and
  // starts the pushing free kick for the other team itself (GC3 penalize.rs); the UI has no
  // separate pushing-free-kick button.
  for (const auto& f : game.pushingFouls()) {
    if (!f.entered) continue;
    entries.push_back({f.gcTime, [=](YAML::Emitter& e) {
                         action(e, f.gcTime - clock.startTime, "penalize", [&](YAML::Emitter& a) {
                           a << YAML::Key << "side" << YAML::Value << sideName(f.offender)
                             << YAML::Key << "player" << YAML::Value << f.player << YAML::Key
                             << "call" << YAML::Value << "foul";
                         });
                       }});
  }
  // Ties keep the order above (a goal before the state change it causes).
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.gcTime < b.gcTime - 1e-9; });
  // The scores in a !gameState count the goals entered before it.
  const auto& goals = game.goals();
  for (const Entry& entry : entries) {
    home = away = 0;
    for (const auto& g : goals)
      if (g.gcTime <= entry.gcTime + 1e-9) (g.scorer == core::sim::Team::Home ? home : away) += 1;
    entry.write(out);
  }
  if (!out.good()) return core::Error{path.string() + ": YAML emitter: " + out.GetLastError()};
  std::ofstream file(path);
  file << out.c_str() << "\n";
  file.close();
  if (!file) return core::Error{path.string() + ": cannot write the GameController log"};
  return core::Ok{};
}

}  // namespace kicklab::demo
