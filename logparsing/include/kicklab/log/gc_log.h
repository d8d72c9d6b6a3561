#pragma once
// GameController logs (DESIGN.md §4) as a list of timed events.
//
// - GameController 3: YAML, appended entries `{timestamp: {secs, nanos}, entry: !<kind> ...}`
//   (either one document per entry or one sequence item per entry; both are read). `!metadata`
//   carries the wall clock (RFC 3339); `!gameState` the state; `!action` the referee's actions
//   (`goal`, `freeSetPlay` = the "Playing" whistle, `startSetPlay`, `penalize`, ...). Unknown
//   tags are skipped. The actions' YAML is serde's of GameController3 (commit 36353e451):
//   `VAction` is `#[serde(tag = "type", content = "args", rename_all = "camelCase")]`
//   (game_controller_core/src/action.rs), so an action is `{type: penalize, args: {side: away,
//   player: 3, call: foul}}`; `Side` is "home"/"away", `PlayerNumber` a plain number, `SetPlay`
//   and `PenaltyCall` camelCase names (types.rs); `Option` fields may be `null`.
// - Older Java GameController: text lines `yyyy.M.dd-kk.mm.ss: <message>` (1 s resolution).
//
// A malformed entry or line is reported (source and line; for a YAML syntax error also the
// column) and skipped; the rest is kept. A UTF-8 byte order mark at the start is skipped.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/core/result.h"

namespace kicklab::log {

enum class GcEventKind {
  StateChange,  ///< `state` holds INITIAL, READY, SET, PLAYING, FINISHED, STANDBY, TIMEOUT
  Goal,         ///< `detail`: the side (GC3: "home"/"away") or colour (Java: "blue"); GC3 `side`
  Whistle,      ///< the referee's "Playing" whistle (GC3 `freeSetPlay`)
  Action,       ///< any other referee action; `detail` is its name or message
  /// GC3 only: a set play starts; `setPlay`, `side` (the team that executes it, "" when GC3
  /// logged none). From `startSetPlay` (actions/start_set_play.rs), and from a `penalize` whose
  /// call starts one as GC3 executes it (actions/penalize.rs: `foul` → pushingFreeKick,
  /// `penaltyKick` → penaltyKick, each for the other side); that one follows its Penalty event
  /// at the same time, with `detail` "penalize".
  SetPlay,
  /// GC3 only: `penalize` (actions/penalize.rs): `side` of the penalized player, `player` (0
  /// when the call applies to the whole team: GC3 `player: null`), `call`.
  Penalty,
};

struct GcEvent {
  double time = 0.0;  ///< s since the log's start (GC3: GameController start; Java: first line)
  /// Seconds since 1970-01-01T00:00 of the log's wall clock, when known: UTC for GC3 (from the
  /// metadata), the GameController machine's local time (no zone) for Java logs.
  std::optional<double> wallClock;
  GcEventKind kind = GcEventKind::Action;
  std::string state;    ///< for StateChange
  std::string detail;   ///< action name, goal side/colour, or the Java message
  std::string side;     ///< Goal, SetPlay, Penalty (GC3): "home" / "away" as GC3 writes them
  std::string setPlay;  ///< SetPlay: kickOff, kickIn, goalKick, cornerKick, pushingFreeKick,
                        ///< penaltyKick (GC3 SetPlay names)
  int player = 0;       ///< Penalty: the penalized player's number, 0 for the whole team
  std::string call;     ///< Penalty: the GC3 PenaltyCall name ("pushing", "foul", ...)
};

enum class GcLogFormat { GameController3Yaml, JavaText };

struct GcLog {
  GcLogFormat format = GcLogFormat::GameController3Yaml;
  std::optional<double> startWallClock;  ///< wall clock at time 0, when known
  std::vector<GcEvent> events;           ///< in log order
  std::vector<std::string> problems;     ///< one line each: "<source>: line N: cause"
};

std::string_view gcEventKindName(GcEventKind kind);

/// Parses GameController 3 YAML text. Error only when nothing in it is a GC3 entry; the error
/// is then the first problem (with its line) when there was one.
core::Result<GcLog> parseGc3Log(const std::string& text, const std::string& source);
/// Parses Java GameController text. Error only when no line has the timestamp format.
core::Result<GcLog> parseJavaGcLog(const std::string& text, const std::string& source);
/// Reads a file and picks the format by its content.
core::Result<GcLog> readGcLog(const std::filesystem::path& path);

/// Parses "YYYY-MM-DDTHH:MM:SS[.frac](Z|±HH:MM)" to seconds since the Unix epoch (UTC).
std::optional<double> parseRfc3339(const std::string& text);

}  // namespace kicklab::log
