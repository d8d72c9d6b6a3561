#pragma once
// GameController logs (DESIGN.md §4) as a list of timed events.
//
// - GameController 3: YAML, appended entries `{timestamp: {secs, nanos}, entry: !<kind> ...}`
//   (either one document per entry or one sequence item per entry; both are read). `!metadata`
//   carries the wall clock (RFC 3339); `!gameState` the state; `!action` the referee's actions
//   (`goal`, `freeSetPlay` = the "Playing" whistle, ...). Unknown tags are skipped.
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
  Goal,         ///< `detail`: the side (GC3: "home"/"away") or colour (Java: "blue")
  Whistle,      ///< the referee's "Playing" whistle (GC3 `freeSetPlay`)
  Action,       ///< any other referee action; `detail` is its name or message
};

struct GcEvent {
  double time = 0.0;  ///< s since the log's start (GC3: GameController start; Java: first line)
  /// Seconds since 1970-01-01T00:00 of the log's wall clock, when known: UTC for GC3 (from the
  /// metadata), the GameController machine's local time (no zone) for Java logs.
  std::optional<double> wallClock;
  GcEventKind kind = GcEventKind::Action;
  std::string state;   ///< for StateChange
  std::string detail;  ///< action name, goal side/colour, or the Java message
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
