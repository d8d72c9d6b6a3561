#pragma once
// Each `replay` subcommand registers itself on the CLI11 app; its callback runs the library
// function and sets `exitCode` (0 ok, 1 failure, 2 usage).

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "kicklab/db/database.h"
#include "kicklab/pipeline/media.h"

namespace kicklab::cli {

/// Exit code of a usage error (bad option, bad value): documented as 2.
inline constexpr int kUsageExit = 2;

/// A number option's check: finite (not nan, not inf) and within [min, max]. CLI::Range alone
/// lets nan through (every comparison with nan is false).
inline CLI::Validator finiteRange(double min, double max) {
  std::ostringstream range;
  range << "[" << min << ", " << max << "]";
  return CLI::Validator(
      [min, max, text = range.str()](std::string& value) -> std::string {
        double v = 0;
        std::istringstream in(value);
        if (!(in >> v) || !(in >> std::ws).eof()) return "'" + value + "' is not a number";
        if (!std::isfinite(v) || v < min || v > max)
          return "'" + value + "' is not a finite number in " + text;
        return {};
      },
      "NUMBER in " + range.str());
}

/// An unsigned option's check (a seed): digits only, so "-1" is refused instead of wrapping to
/// 2^64 - 1, and at most 2^64 - 1 (2^64 is refused instead of wrapping to 0). No description: the
/// option's --help line stays as documented.
inline CLI::Validator noMinusSign() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value.find('-') != std::string::npos)
          return "'" + value + "' is not a number from 0 up (no minus sign)";
        std::uint64_t v = 0;
        const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
        if (r.ec == std::errc::result_out_of_range)
          return "'" + value + "' is more than 18446744073709551615";
        return {};
      },
      "");
}

/// A time's check: a finite number, not below 0 (nan, inf and -1 are usage errors). No
/// description: the option's --help line stays as documented.
inline CLI::Validator finiteTime() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        double v = 0;
        std::istringstream in(value);
        if (!(in >> v) || !(in >> std::ws).eof()) return "'" + value + "' is not a number";
        if (!std::isfinite(v) || v < 0) return "'" + value + "' is not a finite time from 0 up";
        return {};
      },
      "");
}

/// The check of every option naming a database: one that is kept. An empty path and SQLite's
/// ":memory:" (gone when the command ends, so an import would "succeed" and keep nothing) are
/// usage errors. No description: the option's --help line stays as documented.
inline CLI::Validator keptDatabase() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        if (value.empty()) return "an empty path names no database";
        if (value == ":memory:")
          return "':memory:' keeps nothing after the command; give a file or a postgresql:// URI";
        return {};
      },
      "");
}

/// Open options with `mode` (see db::OpenMode: which commands may create or write a database).
inline db::OpenOptions openMode(db::OpenMode mode) {
  db::OpenOptions options;
  options.mode = mode;
  return options;
}

void addDbCommand(CLI::App& app, int& exitCode);
/// Adds `--media DIR` to a command that opens stored media (videos, robot logs, GameController
/// logs): where this machine keeps its copy of the game folders (pipeline/media.h).
inline CLI::Option* addMediaOption(CLI::App* cmd, std::string& dir) {
  return cmd->add_option("--media", dir,
                         "Folder holding this machine's copy of the game folders: media not at "
                         "their stored paths are found below it by size and content hash");
}

/// The locator for `--media DIR` ("" = stored paths only). A missing DIR or one that is not a
/// folder is a usage error: one line, to be reported before anything is opened.
inline core::Result<pipeline::MediaLocator> mediaLocator(const std::string& dir) {
  if (dir.empty()) return pipeline::MediaLocator{};
  return pipeline::MediaLocator::open(dir);
}

void addDecideCommand(CLI::App& app, int& exitCode);
void addDemoCommand(CLI::App& app, int& exitCode);
void addImportCommand(CLI::App& app, int& exitCode);
void addRunCommand(CLI::App& app, int& exitCode);
void addSyncCommand(CLI::App& app, int& exitCode);
void addFrameCommand(CLI::App& app, int& exitCode);
void addLabelsCommand(CLI::App& app, int& exitCode);
void addReportCommand(CLI::App& app, int& exitCode);
void addExperimentCommand(CLI::App& app, int& exitCode);
void addInspectCommand(CLI::App& app, int& exitCode);
void addSuggestCommand(CLI::App& app, int& exitCode);
void addCalibrateCommand(CLI::App& app, int& exitCode);

}  // namespace kicklab::cli
