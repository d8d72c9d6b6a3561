#include "kicklab/pipeline/replay_run.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <span>
#include <sstream>
#include <thread>

#include "kicklab/base/output_file.h"
#include "kicklab/base/parallel_for.h"
#include "kicklab/config/kick_rules_file.h"
#include "kicklab/config/presets.h"
#include "kicklab/db/database.h"
#include "kicklab/db/transaction.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/pipeline/decision_report.h"
#include "kicklab/pipeline/media.h"

namespace kicklab::pipeline {
namespace fs = std::filesystem;
using core::ActionType;

namespace {

// The logged best action in the replay's vocabulary: "none" means the robot turned.
std::string loggedName(const std::string& s) {
  return s == "none" ? "turn" : s;
}

// A robot log whose logged decisions are replayed, and where it is on this machine.
struct DecisionLog {
  std::string game;
  db::RobotLog log;
  std::string file;
};

// The event states to replay (kicks, all) and the robot logs whose decision frames are (the
// Decisions selection).
struct Collected {
  std::vector<ReplayedState> states;
  std::vector<DecisionLog> decisionLogs;
};

core::Result<Collected> collectStates(db::Database& db, const RunOptions& o) {
  auto games = db.games();
  if (!games) return core::Error{games.error()};
  std::vector<ReplayedState> out;
  std::vector<DecisionLog> decisionLogs;
  MediaLocator storedPaths;
  MediaLocator& media = o.media != nullptr ? *o.media : storedPaths;
  bool found = false;
  for (const auto& g : *games) {
    if (!o.game.empty() && g.name != o.game) continue;
    found = true;
    auto logs = db.robotLogs(g.id);
    if (!logs) return core::Error{logs.error()};
    for (const auto& l : *logs) {
      if (o.events != EventSelection::Decisions) {
        auto events = db.kickEvents(l.id);
        if (!events) return core::Error{events.error()};
        for (const auto& e : *events) {
          if (o.events == EventSelection::Kicks && e.action == "turn") continue;
          ReplayedState s;
          s.eventId = e.id;
          s.game = g.name;
          s.robot = l.playerNumber;
          s.frame = e.beginFrame;
          s.executed = e.action;
          s.logged = e.loggedBestAction.empty() ? "" : loggedName(e.loggedBestAction);
          s.state.robot = {{e.poseX, e.poseY}, e.poseRot};
          s.state.ball = {e.ballX, e.ballY};
          s.seed = core::Rng::deriveSeed(o.seed, static_cast<std::uint64_t>(e.id));
          out.push_back(std::move(s));
        }
        continue;
      }
      auto local = media.locate(mediaRef(l));
      if (!local) return core::Error{local.error()};
      decisionLogs.push_back({g.name, l, *local});
    }
  }
  if (!found && !o.game.empty()) return core::Error{db.path() + ": no game named '" + o.game + "'"};
  return Collected{std::move(out), std::move(decisionLogs)};
}

// The logged decision frames of `logs`, read on `threads` threads, each log into its own slot,
// joined in the given order.
core::Result<std::vector<ReplayedState>> readDecisionFrames(std::span<const DecisionLog> logs,
                                                            const log::KickRules& rules,
                                                            const RunOptions& o) {
  std::vector<std::vector<ReplayedState>> perLog(logs.size());
  std::vector<std::string> errors(logs.size());
  base::parallelFor(logs.size(), std::max(1, o.threads), [&](std::size_t i) {
    const DecisionLog& d = logs[i];
    auto reader = log::LogReader::open(d.file);
    if (!reader) {
      errors[i] = reader.error();
      return;
    }
    const auto analysis = log::analyzeLog(*reader, rules);
    for (const auto& st : analysis.states) {
      if (!st.bestAction || *st.bestAction == ActionType::None || !st.hasPose || !st.hasBall)
        continue;
      ReplayedState s;
      s.game = d.game;
      s.robot = d.log.playerNumber;
      s.frame = st.frame;
      s.logged = std::string(core::actionName(*st.bestAction));
      s.state.robot = st.robotPose;
      s.state.ball = st.ballField;
      s.seed =
          core::Rng::deriveSeed(o.seed ^ (static_cast<std::uint64_t>(d.log.id) << 40), st.frame);
      perLog[i].push_back(std::move(s));
    }
  });
  std::vector<ReplayedState> out;
  for (std::size_t i = 0; i < logs.size(); ++i) {
    if (!errors[i].empty()) return core::Error{errors[i]};
    out.insert(out.end(), std::make_move_iterator(perLog[i].begin()),
               std::make_move_iterator(perLog[i].end()));
    std::vector<ReplayedState>().swap(perLog[i]);
  }
  return out;
}

// Decides every state on o.threads threads (a decision frame's samples are dropped once
// decided: it is only counted and written as figures); progress(done) from the calling thread.
void decideAll(std::vector<ReplayedState>& states, const RunOptions& o,
               const core::PotentialField& potential,
               const std::function<void(std::size_t)>& progress) {
  std::atomic<std::size_t> next{0}, done{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < states.size(); i = next++) {
      core::Rng rng(states[i].seed);
      states[i].decision = core::decide(states[i].state, o.field, o.params, potential, rng);
      if (states[i].eventId == 0)
        for (auto& ev : states[i].decision.evaluations) ev.dropSamples();
      ++done;
    }
  };
  const int threads = std::max(1, o.threads);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  if (progress) {
    // The calling thread reports progress while the pool works, then helps finish.
    std::thread worker(work);
    while (done.load() < states.size()) {
      progress(done.load());
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    worker.join();
    progress(states.size());
  } else {
    work();
  }
  for (auto& t : pool) t.join();
}

// One replayed state counted into the summary.
void count(const ReplayedState& s, RunSummary& summary) {
  const std::string replayed(core::actionName(s.decision.action));
  ++summary.states;
  if (!s.logged.empty()) {
    ++summary.withLogged;
    summary.agreements += s.logged == replayed;
    ++summary.confusion[s.logged][replayed];
  }
  if (!s.executed.empty() && s.executed != "turn") {
    for (const auto& ev : s.decision.evaluations)
      if (core::actionName(ev.type) == s.executed) {
        ++summary.executedJudged;
        summary.executedRisky += !ev.acceptable;
      }
  }
}

// Every logged decision frame, streamed: a batch of logs (two per thread) is read, decided and
// counted, then dropped unless o.keepStates; memory is bounded by a batch, whatever the number
// of logs. Nothing is stored in the database (decision frames are not events).
core::Result<std::vector<ReplayedState>> replayDecisionFrames(const std::vector<DecisionLog>& logs,
                                                              const RunOptions& o,
                                                              RunSummary& summary) {
  std::vector<ReplayedState> kept;
  if (logs.empty()) return kept;
  auto rules = config::loadKickRules();
  if (!rules) return core::Error{rules.error()};
  const core::StrategicPotential potential(o.field);
  const std::size_t batch = 2 * static_cast<std::size_t>(std::max(1, o.threads));
  double seconds = 0.0;
  for (std::size_t b = 0; b < logs.size(); b += batch) {
    auto states = readDecisionFrames(
        std::span<const DecisionLog>(logs).subspan(b, std::min(batch, logs.size() - b)), *rules, o);
    if (!states) return core::Error{states.error()};
    const auto start = std::chrono::steady_clock::now();
    decideAll(*states, o, potential, {});
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const ReplayedState& s : *states) count(s, summary);
    if (o.keepStates)
      kept.insert(kept.end(), std::make_move_iterator(states->begin()),
                  std::make_move_iterator(states->end()));
    if (o.progress) o.progress(std::min(logs.size(), b + batch), logs.size());
  }
  summary.seconds = seconds;
  return kept;
}

}  // namespace

core::Result<std::vector<ReplayedState>> replayRun(db::Database& db, const RunOptions& o,
                                                   RunSummary& summary) {
  auto collected = collectStates(db, o);
  if (!collected) return core::Error{collected.error()};
  if (o.events == EventSelection::Decisions) {
    summary = {};
    summary.parameterSet = o.params.name;
    return replayDecisionFrames(collected->decisionLogs, o, summary);
  }
  std::vector<ReplayedState>& states = collected->states;

  const core::StrategicPotential potential(o.field);
  const auto start = std::chrono::steady_clock::now();
  decideAll(states, o, potential,
            o.progress ? std::function<void(std::size_t)>(
                             [&](std::size_t done) { o.progress(done, states.size()); })
                       : std::function<void(std::size_t)>());
  summary = {};
  summary.parameterSet = o.params.name;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  auto tx = db.begin();
  if (!tx) return core::Error{tx.error()};
  std::size_t changed = 0;  // stored results of this parameter set that this run would change
  for (const ReplayedState& s : states) {
    count(s, summary);
    const std::string replayed(core::actionName(s.decision.action));
    if (s.eventId == 0) continue;
    db::ReplayedDecision d;
    d.eventId = s.eventId;
    d.parameterSet = o.params.name;
    d.chosenAction = replayed;
    d.perActionJson = decisionToJson(s.decision, true).dump();
    d.seed = s.seed;
    if (!o.overwrite) {
      auto stored = db.replayedDecisions(s.eventId);
      if (!stored) return core::Error{stored.error()};
      for (const auto& x : *stored)
        changed += x.parameterSet == d.parameterSet &&
                   (x.chosenAction != d.chosenAction || x.perActionJson != d.perActionJson ||
                    x.seed != d.seed);
    }
    if (auto id = db.upsertReplayedDecision(d); !id) return core::Error{id.error()};
  }
  // The transaction rolls back: a refused run changes nothing stored.
  if (changed > 0)
    return core::Error{db.path() + ": parameter set '" + o.params.name +
                       "': " + std::to_string(changed) +
                       " stored results would change (this run's values or seed differ from "
                       "the stored run's); --overwrite replaces them, --name NAME stores these "
                       "under another name; nothing stored"};
  if (auto c = tx->commit(); !c) return core::Error{c.error()};
  return states;
}

core::Status writeRunOutput(const fs::path& out, const std::vector<ReplayedState>& states) {
  // Built whole, then written at once: a full disk leaves the old file or none (output_file.h).
  std::ostringstream f;
  if (out.extension() == ".json") {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& s : states) {
      nlohmann::json j = decisionToJson(s.decision, false);
      j["event_id"] = s.eventId;
      j["game"] = s.game;
      j["robot"] = s.robot;
      j["frame"] = s.frame;
      j["executed"] = s.executed;
      j["logged_best_action"] = s.logged;
      j["seed"] = s.seed;
      j["pose"] = {s.state.robot.translation.x(), s.state.robot.translation.y(),
                   core::radToDeg(s.state.robot.rotation)};
      j["ball"] = {s.state.ball.x(), s.state.ball.y()};
      all.push_back(std::move(j));
    }
    f << all.dump(1) << "\n";
  } else {
    f << "event_id,game,robot,frame,executed,logged_best_action,replayed_action,turn_angle_deg,"
         "pose_x,pose_y,pose_rot_deg,ball_x,ball_y";
    for (const char* a : {"none", "kick_short", "kick_long", "sidekick_left", "sidekick_right"})
      f << ",p_inplay_" << a << ",p_goalopp_" << a << ",p_goalown_" << a << ",potential_" << a;
    f << "\n";
    for (const auto& s : states) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%lld,%s,%d,%lld,%s,%s,%s,%.2f,%.4f,%.4f,%.2f,%.4f,%.4f",
                    static_cast<long long>(s.eventId), s.game.c_str(), s.robot,
                    static_cast<long long>(s.frame), s.executed.c_str(), s.logged.c_str(),
                    std::string(core::actionName(s.decision.action)).c_str(),
                    core::radToDeg(s.decision.turnAngle), s.state.robot.translation.x(),
                    s.state.robot.translation.y(), core::radToDeg(s.state.robot.rotation),
                    s.state.ball.x(), s.state.ball.y());
      f << buf;
      for (ActionType t : {ActionType::None, ActionType::KickShort, ActionType::KickLong,
                           ActionType::SidekickLeft, ActionType::SidekickRight}) {
        const core::ActionEvaluation* ev = nullptr;
        for (const auto& e : s.decision.evaluations)
          if (e.type == t) ev = &e;
        if (ev == nullptr) {
          f << ",,,,";
          continue;
        }
        std::snprintf(buf, sizeof buf, ",%.4f,%.4f,%.4f,%.5f", ev->inPlayShare(),
                      ev->share(core::SampleLabel::GoalOpp), ev->share(core::SampleLabel::GoalOwn),
                      ev->meanPotential);
        f << buf;
      }
      f << "\n";
    }
  }
  return base::writeOutputFile(out, f.str());
}

std::string formatRunSummary(const RunSummary& s) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "parameter set: %s\nreplayed states: %zu in %.3f s (%.0f/s)\n",
                s.parameterSet.c_str(), s.states, s.seconds,
                s.seconds > 0 ? s.states / s.seconds : 0.0);
  out += line;
  if (s.withLogged > 0) {
    std::snprintf(line, sizeof line,
                  "agreement with the logged attack.best_action: %zu of %zu (%.2f %%)\n",
                  s.agreements, s.withLogged, 100.0 * s.agreements / s.withLogged);
    out += line;
    const std::vector<std::string> names{"turn", "kick_short", "kick_long", "sidekick_left",
                                         "sidekick_right"};
    std::snprintf(line, sizeof line, "\n%-16s", "logged \\ replay");
    out += line;
    for (const auto& n : names) {
      std::snprintf(line, sizeof line, " %14s", n.c_str());
      out += line;
    }
    out += "\n";
    for (const auto& row : names) {
      const auto it = s.confusion.find(row);
      std::snprintf(line, sizeof line, "%-16s", row.c_str());
      out += line;
      for (const auto& col : names) {
        std::size_t c = 0;
        if (it != s.confusion.end())
          if (const auto jt = it->second.find(col); jt != it->second.end()) c = jt->second;
        std::snprintf(line, sizeof line, " %14zu", c);
        out += line;
      }
      out += "\n";
    }
  }
  if (s.executedJudged > 0) {
    std::snprintf(line, sizeof line,
                  "\nexecuted kicks this parameter set judges too risky (eq. 3.29): %zu of %zu "
                  "(%.2f %%)\n",
                  s.executedRisky, s.executedJudged, 100.0 * s.executedRisky / s.executedJudged);
    out += line;
  }
  return out;
}

}  // namespace kicklab::pipeline
