#pragma once
// `replay suggest`: label suggestions for every kick event of the selected games, from the
// robot logs and the GameController log the database names, stored with
// db::Database::putSuggestions (never touching a person's labels; recomputing is idempotent).

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "kicklab/config/suggestion_rules.h"
#include "kicklab/core/field.h"
#include "kicklab/core/result.h"
#include "kicklab/db/records.h"
#include "kicklab/suggest/evidence.h"
#include "kicklab/suggest/rules_engine.h"

namespace kicklab::db {
class Database;
}
namespace kicklab::pipeline {
class MediaLocator;
}

namespace kicklab::suggest {

/// The evidence of one game read from its files: every robot log on the game clock (the
/// GameController log's, paired through each log's game.state changes; else the stored sync's
/// video clock), the GameController's entries, and the game's kick events on that clock.
/// Problems (an unreadable log, a log without a clock) go to `report`, one line each; such a
/// log is left out. Error only when the database cannot be read.
struct GameInput {
  GameEvidence evidence;
  std::vector<KickOnClock> kicks;
  /// Which of several GameController logs is used and why (pipeline/gc_choice.h); "" with one
  /// log or none. Not a problem: the caller says it (a log that fits none is reported as one).
  std::string gcChoice;
};
/// Files are found through `media` (nullptr: at their stored paths); one that is not found is
/// a problem reported like an unreadable one.
core::Result<GameInput> gatherEvidence(db::Database& db, const db::Game& game,
                                       const std::function<void(const std::string&)>& report,
                                       pipeline::MediaLocator* media = nullptr);

/// Our side ("home" / "away", "" unknown) from where the goals fell: before a goal the robots
/// saw the ball near the goal it went into; near the opponent goal (x > 0) the goal is ours.
std::string ownSideFromGoals(const GameEvidence& ev, const core::FieldGeometry& field);

struct SuggestOptions {
  std::string game;                                ///< only this game (name); "" = all games
  std::function<void(const std::string&)> report;  ///< problems, one line each
  /// Where the logs are found (`--media`); nullptr = at their stored paths. Not owned.
  pipeline::MediaLocator* media = nullptr;
};

struct SuggestSummary {
  int games = 0;
  int events = 0;
  int uncertainEvents = 0;  ///< events with a label unknown or below rules.confidentFrom
  /// Per label: how many yes, no, unknown.
  std::map<std::string, std::array<int, 3>> counts;
  std::vector<std::string> problems;
};

core::Result<SuggestSummary> suggestGames(db::Database& db, const SuggestOptions& options,
                                          const config::SuggestionRules& rules,
                                          const core::FieldGeometry& field);

/// The summary as text: one line per label with its yes / no / unknown counts.
std::string formatSuggestSummary(const SuggestSummary& s);

}  // namespace kicklab::suggest
