#include "kicklab/suggest/suggest.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "game_clock.h"
#include "gc_moments.h"
#include "kicklab/config/kick_rules_file.h"
#include "kicklab/db/database.h"
#include "kicklab/log/gc_log.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/log/log_reader.h"
#include "kicklab/pipeline/gc_choice.h"
#include "kicklab/pipeline/media.h"
#include "kicklab/pipeline/sync.h"

namespace kicklab::suggest {
namespace {

using core::Error;

Observation observe(const log::LoggedState& s) {
  Observation o;
  o.time = s.timeMs / 1000.0;
  o.hasPose = s.hasPose;
  o.pose = s.robotPose;
  o.poseValid = s.poseValid;
  o.hasBall = s.hasBall;
  o.ballKnown = s.ballKnown;
  o.ballAge = s.ballAge;
  o.ball = s.ballField;
  o.fallDownState = s.fallDownState;
  o.executedMotion = s.executedMotion;
  return o;
}

std::vector<detail::StateChange> stateChanges(const std::vector<log::LoggedState>& states) {
  std::vector<detail::StateChange> out;
  std::string last;
  for (const log::LoggedState& s : states) {
    if (s.gameState.empty() || s.gameState == last) continue;
    last = s.gameState;
    out.push_back({s.timeMs / 1000.0, s.gameState});  // KickLab names: lower case
  }
  return out;
}

}  // namespace

std::string ownSideFromGoals(const GameEvidence& ev, const core::FieldGeometry& field) {
  int home = 0, away = 0;
  for (const GcMoment& m : ev.gameController) {
    if (m.kind != GcMoment::Kind::kGoal || (m.side != "home" && m.side != "away")) continue;
    std::vector<double> xs;
    for (const RobotTrack& r : ev.robots)
      for (const Observation& o : r.cycles)
        if (o.time >= m.time - 5.0 && o.time <= m.time - 0.3 && o.hasBall && o.ballKnown &&
            o.ballAge < 0.5)
          xs.push_back(o.ball.x());
    if (xs.empty()) continue;
    std::nth_element(xs.begin(), xs.begin() + static_cast<long>(xs.size() / 2), xs.end());
    const double x = xs[xs.size() / 2];
    if (std::abs(x) < field.xOpponentGoal / 2) continue;
    const bool ours = x > 0;
    ((m.side == "home") == ours ? home : away) += 1;
  }
  if (home > away) return "home";
  if (away > home) return "away";
  return "";
}

core::Result<GameInput> gatherEvidence(db::Database& db, const db::Game& game,
                                       const std::function<void(const std::string&)>& report,
                                       pipeline::MediaLocator* media) {
  pipeline::MediaLocator storedPaths;
  pipeline::MediaLocator& locator = media != nullptr ? *media : storedPaths;
  const auto say = [&](const std::string& line) {
    if (report) report(line);
  };
  GameInput in;
  std::vector<log::GcEvent> gcEvents;
  double gcResolution = 0.0;  // s: the GameController log's (log::gcLogResolution)
  // Several GameController logs: the one that fits the robot logs (pipeline/gc_choice.h), whose
  // moments are read for that only.
  auto choice = pipeline::chooseGcLog(
      db, game, locator,
      [&locator](const db::RobotLog& l) -> core::Result<std::vector<pipeline::LogMoment>> {
        auto local = locator.locate(pipeline::mediaRef(l));
        if (!local) return Error{local.error()};
        return pipeline::readLogMoments(*local);
      },
      report, "(suggestions without the GameController log)");
  if (!choice) return Error{choice.error()};
  if (choice->storedPath.empty() && !choice->line.empty())
    say(choice->line);  // none fits: a problem
  else
    in.gcChoice = choice->line;
  if (!choice->storedPath.empty()) {
    auto gc = log::readGcLog(choice->path);
    if (!gc) {
      say(gc.error() + " (suggestions without the GameController log)");
    } else {
      for (const std::string& p : gc->problems) say(p);
      gcEvents = gc->events;
      in.evidence.hasGameController = !gcEvents.empty();
      gcResolution = log::gcLogResolution(gc->format);
      in.evidence.gameController = detail::gcMoments(gcEvents, gcResolution);
    }
  }
  std::vector<detail::StateChange> gcStates;
  for (const GcMoment& m : in.evidence.gameController)
    if (m.kind == GcMoment::Kind::kState) gcStates.push_back({m.time, m.state});

  auto rules = config::loadKickRules();
  if (!rules) return Error{rules.error()};
  auto logs = db.robotLogs(game.id);
  if (!logs) return Error{logs.error()};
  for (const db::RobotLog& l : *logs) {
    auto local = locator.locate(pipeline::mediaRef(l));
    if (!local) {
      say(local.error() + " (left out of the suggestions)");
      continue;
    }
    auto reader = log::LogReader::open(*local);
    if (!reader) {
      say(reader.error() + " (left out of the suggestions)");
      continue;
    }
    const log::LogAnalysis analysis = log::analyzeLog(*reader, *rules);
    if (analysis.states.empty()) {
      say(l.path + ": no readable behavior frame (left out of the suggestions)");
      continue;
    }
    RobotTrack track;
    track.logId = l.id;
    track.player = l.playerNumber;
    // The log's clock on the game clock: the GameController's through game.state changes, else
    // the video's through the stored sync.
    double drift = 0.0;
    bool placed = false;
    if (in.evidence.hasGameController) {
      if (auto fit =
              detail::fitGameClock(stateChanges(analysis.states), gcStates, 0.5, 2, gcResolution)) {
        track.logToGameOffset = fit->offset;
        track.clockBasis = std::to_string(fit->pairs) +
                           " game-state changes paired with the "
                           "GameController log";
        placed = true;
      }
    }
    if (!placed && !in.evidence.hasGameController) {
      auto sync = db.latestSync(l.id);
      if (!sync) return Error{sync.error()};
      if (*sync) {
        track.logToGameOffset = (*sync)->offsetMs / 1000.0;
        drift = (*sync)->drift;
        track.clockBasis = "stored sync (" + (*sync)->method + ")";
        placed = true;
      }
    }
    if (!placed) {
      say(l.path +
          (in.evidence.hasGameController
               ? ": its game.state changes do not pair with the GameController log"
               : ": not synchronised (run replay sync)") +
          "; left out of the suggestions");
      continue;
    }
    const auto toGame = [&](double robotSeconds) {
      return (1.0 + drift) * robotSeconds + track.logToGameOffset;
    };
    track.cycles.reserve(analysis.states.size());
    for (const log::LoggedState& s : analysis.states) {
      Observation o = observe(s);
      o.time = toGame(o.time);
      track.cycles.push_back(std::move(o));
    }
    std::sort(track.cycles.begin(), track.cycles.end(),
              [](const Observation& a, const Observation& b) { return a.time < b.time; });
    auto events = db.kickEvents(l.id);
    if (!events) return Error{events.error()};
    const std::size_t index = in.evidence.robots.size();
    for (const db::KickEvent& e : *events)
      in.kicks.push_back(
          {e.id, index, toGame(e.beginMs / 1000.0), toGame(e.endMs / 1000.0), e.action});
    in.evidence.robots.push_back(std::move(track));
  }
  return in;
}

core::Result<SuggestSummary> suggestGames(db::Database& db, const SuggestOptions& options,
                                          const config::SuggestionRules& rules,
                                          const core::FieldGeometry& field) {
  auto games = db.games();
  if (!games) return Error{games.error()};
  SuggestSummary summary;
  const auto report = [&](const std::string& line) {
    summary.problems.push_back(line);
    if (options.report) options.report(line);
  };
  bool found = options.game.empty();
  for (const db::Game& game : *games) {
    if (!options.game.empty() && game.name != options.game) continue;
    found = true;
    auto input = gatherEvidence(db, game, report, options.media);
    if (!input) return Error{input.error()};
    if (!input->gcChoice.empty() && options.report) options.report(input->gcChoice);
    input->evidence.ownSide = ownSideFromGoals(input->evidence, field);
    // One transaction per game: all of its events' suggestions, or none (a game's write is
    // short, so the app's label writes wait at most that long). A failure says what is stored.
    const auto failed = [&](const std::string& error) {
      return Error{error + " (the suggestions of game " + game.name + " half " +
                   std::to_string(game.half) + " are unchanged; " +
                   (summary.games == 0 ? std::string("nothing was replaced")
                                       : std::to_string(summary.games) +
                                             (summary.games == 1 ? " game" : " games") +
                                             " before it have new ones") +
                   ")"};
    };
    auto tx = db.begin();
    if (!tx) return failed(tx.error());
    for (const KickOnClock& k : input->kicks) {
      const auto suggestions = suggestLabels(k, input->kicks, input->evidence, rules, field);
      if (auto s = db.putSuggestions(k.eventId, suggestions); !s) return failed(s.error());
      bool uncertain = false;
      for (const db::Suggestion& g : suggestions) {
        auto& c = summary.counts[g.key];
        c[static_cast<std::size_t>(g.value)] += 1;
        uncertain = uncertain || g.value == db::SuggestedValue::kUnknown ||
                    g.confidence < rules.confidentFrom;
      }
      summary.uncertainEvents += uncertain;
      ++summary.events;
    }
    if (auto s = tx->commit(); !s) return failed(s.error());
    ++summary.games;
  }
  if (!found) return Error{"no game named '" + options.game + "' in " + db.path()};
  return summary;
}

std::string formatSuggestSummary(const SuggestSummary& s) {
  std::ostringstream o;
  o << "suggested " << s.events << " kick events of " << s.games
    << (s.games == 1 ? " game" : " games") << "; " << s.uncertainEvents
    << " with a label unknown or uncertain\n";
  char line[128];
  std::snprintf(line, sizeof line, "%-14s %6s %6s %8s\n", "label", "yes", "no", "unknown");
  o << line;
  for (const std::string& key : suggestedLabels()) {
    const auto it = s.counts.find(key);
    const std::array<int, 3> c = it == s.counts.end() ? std::array<int, 3>{} : it->second;
    std::snprintf(line, sizeof line, "%-14s %6d %6d %8d\n", key.c_str(), c[0], c[1], c[2]);
    o << line;
  }
  return o.str();
}

}  // namespace kicklab::suggest
