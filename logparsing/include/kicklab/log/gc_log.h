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
// - Older Java GameController (2015-2023; gc_java_log.cpp): text lines `yyyy.M.dd-kk.mm.ss:
//   <message>`, 1 s resolution (truncated), the machine's local time. Read as the program at
//   tags RoboCup2015 (a6853f246) and RoboCup2022 (4f7bd7dc9) writes them
//   (tests/logparsing/data/java-gc/FORMAT.md): the header line `<team> (<Colour>) vs <team>
//   (<Colour>)` names the colours (team 0, the left team of the first half, is "home"), goals,
//   penalties (`Player Pushing Red 3`), set plays (`Kick In for Blue`, `Out by Red`) and
//   `Undo N States to <message>`, whose undone events are taken out of `events`.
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
  Goal,         ///< `side` "home"/"away" (Java: from the colour when the header names it);
                ///< `detail`: GC3 the side, Java the colour in lower case ("blue")
  Whistle,      ///< the referee's "Playing" whistle (GC3 `freeSetPlay`)
  Action,       ///< any other referee action; `detail` is its name or message
  /// A set play starts; `setPlay`, `side` (the team that executes it, "" when unknown). Java:
  /// `Kick In|Goal Kick|Corner Kick|Pushing Free Kick|Penalty Kick for <Colour>` (2022), and
  /// 2015's `Out by <Colour>` as setPlay "out" whose `side` and `colour` are the other team's
  /// (it gets the ball; which line the ball crossed the 2015 program did not log). GC3: From
  /// `startSetPlay` (actions/start_set_play.rs), and from a `penalize` whose call starts one as GC3
  /// executes it (actions/penalize.rs: `foul` → pushingFreeKick, `penaltyKick` → penaltyKick, each
  /// for the other side); that one follows its Penalty event at the same time, with `detail`
  /// "penalize".
  SetPlay,
  /// A player penalized: `side` of the penalized player, `player` (0 when the call applies to
  /// the whole team), `call`. GC3: `penalize` (actions/penalize.rs; `player: null` is 0). Java:
  /// `<penalty> <Colour> <n>`, the call named as GC3 names the same rule where it has it
  /// (`Player Pushing` → "pushing", `Inactive Player` → "fallenInactive", `Illegal Motion in
  /// Set` → "motionInSet", `Request for PickUp` → "requestForPickUp", ...), else the Java name
  /// in camelCase ("illegalDefender", "illegalBallContact", "kickoffGoal", "coachMotion").
  Penalty,
};

struct GcEvent {
  double time = 0.0;  ///< s since the log's start (GC3: GameController start; Java: first line)
  /// Seconds since 1970-01-01T00:00 of the log's wall clock, when known: UTC for GC3 (from the
  /// metadata), the GameController machine's local time (no zone) for Java logs.
  std::optional<double> wallClock;
  GcEventKind kind = GcEventKind::Action;
  std::string state;     ///< for StateChange
  std::string detail;    ///< action name, goal side/colour, or the Java message
  std::string side;      ///< Goal, SetPlay, Penalty: "home" / "away" (GC3 as it writes them;
                         ///< Java from the colour, when the header names it)
  std::string setPlay;   ///< SetPlay: kickOff, kickIn, goalKick, cornerKick, pushingFreeKick,
                         ///< penaltyKick (GC3 SetPlay names)
  int player = 0;        ///< Penalty: the penalized player's number, 0 for the whole team
  std::string call;      ///< Penalty: the GC3 PenaltyCall name ("pushing", "foul", ...)
  std::string colour;    ///< Java: the team colour the line names ("Red"), else ""
  std::size_t line = 0;  ///< Java: the 1-based line of the file; 0 for GC3
};

/// A team as the Java GameController's header line names it.
struct GcTeam {
  std::string name;    ///< "Berlin United"
  std::string colour;  ///< "Red"
  std::string side;    ///< "home" for team 0 (listed first: the left team of the first half)
};

enum class GcLogFormat { GameController3Yaml, JavaText };

struct GcLog {
  GcLogFormat format = GcLogFormat::GameController3Yaml;
  std::optional<double> startWallClock;  ///< wall clock at time 0, when known
  std::vector<GcTeam> teams;             ///< Java with a header line: team 0, team 1; else none
  std::vector<GcEvent> events;           ///< in log order; without what an undo took back
  std::vector<GcEvent> undone;           ///< Java: the events `Undo N States` took back
  std::vector<std::string> problems;     ///< one line each: "<source>: line N: cause"
};

std::string_view gcEventKindName(GcEventKind kind);
/// s: how finely a log of this format times its entries: 0 for GameController 3 (ns), 1 for
/// the Java program (whole seconds, truncated: an entry made at 12.9 s is logged at 12 s).
double gcLogResolution(GcLogFormat format);

/// Parses GameController 3 YAML text. Error only when nothing in it is a GC3 entry; the error
/// is then the first problem (with its line) when there was one.
core::Result<GcLog> parseGc3Log(const std::string& text, const std::string& source);
/// Parses Java GameController text. Error only when no line has the timestamp format. Header
/// lines (league, game type, addresses, version) are no events; an undo removes the last N
/// timeline states of the program (a goal and the Ready it causes are one state, as are the
/// other pairs the program writes through Log.setNextMessage) and is checked against the
/// message it names (a mismatch is a problem; the undo is still applied).
core::Result<GcLog> parseJavaGcLog(const std::string& text, const std::string& source);
/// Reads a file and picks the format by its content.
core::Result<GcLog> readGcLog(const std::filesystem::path& path);

/// Parses "YYYY-MM-DDTHH:MM:SS[.frac](Z|±HH:MM)" to seconds since the Unix epoch (UTC).
std::optional<double> parseRfc3339(const std::string& text);

}  // namespace kicklab::log
