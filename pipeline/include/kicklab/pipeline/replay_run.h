#pragma once
// `replay run`: re-runs the kick decision of core/ on every logged state of the database's kick
// events (or on every logged decision frame) with one parameter set, stores the replayed
// decisions and compares them with what the robot decided.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "kicklab/core/decision.h"
#include "kicklab/core/result.h"

namespace kicklab::db {
class Database;
}

namespace kicklab::pipeline {

class MediaLocator;

enum class EventSelection {
  Kicks,      ///< kick events (not turns)
  All,        ///< kick and turn events
  Decisions,  ///< every logged frame with a best action other than none (read from the logs)
};

struct RunOptions {
  core::DecisionParams params;
  core::FieldGeometry field;
  EventSelection events = EventSelection::Kicks;
  int threads = 1;
  std::uint64_t seed = 1;
  std::string game;  ///< only this game; "" = all
  /// From the calling thread: states decided (events), or robot logs done (Decisions).
  std::function<void(std::size_t done, std::size_t total)> progress;
  /// Decisions: false streams — each batch of logs (two per thread) is read, decided, counted
  /// into the summary and dropped, so memory does not grow with the number of logs, and
  /// replayRun returns no states. true: every state is returned (for writeRunOutput).
  bool keepStates = true;
  /// false: when stored results of this parameter set (by name) differ from this run's (other
  /// values under the same name, or another seed), replayRun stores nothing and fails; an
  /// identical re-run is idempotent. true: this run's results replace the stored ones.
  bool overwrite = false;
  /// Where the robot logs are found when they are read (EventSelection::Decisions; `--media`,
  /// media.h); nullptr = at their stored paths. Not owned.
  MediaLocator* media = nullptr;
};

/// One replayed state.
struct ReplayedState {
  std::int64_t eventId = 0;  ///< 0 for decision frames (not events)
  std::string game;
  int robot = 0;
  std::int64_t frame = 0;
  std::string executed;  ///< the event's action ("" for decision frames)
  std::string logged;    ///< attack.best_action as logged ("turn" when it was none)
  core::WorldState state;
  std::uint64_t seed = 0;
  core::Decision decision;
};

struct RunSummary {
  std::string parameterSet;
  std::size_t states = 0, agreements = 0, withLogged = 0;
  /// confusion[logged][replayed] counts.
  std::map<std::string, std::map<std::string, std::size_t>> confusion;
  /// Events whose executed kick the replay judges too risky (not acceptable by eq. 3.29).
  std::size_t executedRisky = 0, executedJudged = 0;
  double seconds = 0.0;  ///< wall time of the decisions
};

/// Replays and, for events, stores each decision (ReplayedDecision keyed by event × preset name),
/// all in one transaction (see RunOptions::overwrite).
/// Results do not depend on the thread count: each state's seed is derived from `seed` and its
/// event id (or log and frame).
core::Result<std::vector<ReplayedState>> replayRun(db::Database& db, const RunOptions& options,
                                                   RunSummary& summary);

/// Writes the replayed states as CSV or JSON (by extension).
core::Status writeRunOutput(const std::filesystem::path& out, const std::vector<ReplayedState>& s);

/// The summary as text: agreement, confusion matrix, risky executed kicks.
std::string formatRunSummary(const RunSummary& summary);

}  // namespace kicklab::pipeline
