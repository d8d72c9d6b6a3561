#pragma once
// What `replay inspect` shows of a GameController log (either kind): the teams, every event as
// read (time, kind, team as home/away and colour, player, call or set play, the line), the
// events an undo took back marked, and the problems.

#include <filesystem>
#include <string>

#include "kicklab/log/gc_log.h"

namespace kicklab::log {

/// True when the file starts like a GameController log rather than a game.log: a Java line
/// "yyyy.M.dd-kk.mm.ss: " or the start of GC3 YAML ("---", "- ", "timestamp:", "%YAML", a
/// comment). Reads at most the first 64 bytes of a regular file; false for anything else (a
/// named pipe is never opened) and when the file cannot be read.
bool looksLikeGcLog(const std::filesystem::path& path);

/// The log as text: a header line, one line per event (undone ones marked), the problems.
std::string formatGcLog(const GcLog& log, const std::string& file);

/// The same as one JSON object: file, format ("gc3" | "java"), teams [{name, colour, side}],
/// events [{time, line, kind, state, side, colour, player, call, set_play, detail, undone}] in
/// log order (undone ones included, "undone": true), problems [].
std::string gcLogJson(const GcLog& log, const std::string& file);

}  // namespace kicklab::log
