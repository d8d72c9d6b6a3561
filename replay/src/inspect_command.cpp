// `replay inspect LOG [--json] [--rules FILE]`: what a NaoTH game.log holds, or, for a
// GameController log (either kind, told by its first bytes), every event as read.

#include <iostream>

#include "commands.h"
#include "kicklab/config/presets.h"
#include "kicklab/log/gc_log_summary.h"
#include "kicklab/log/log_summary.h"

namespace kicklab::cli {

void addInspectCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string log, rules;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "inspect",
      "Frames, time span, gaps, representations, behavior and kick events of a game.log; the "
      "events of a GameController log");
  cmd->add_option("LOG", opt->log, "NaoTH game.log or GameController log")->required();
  cmd->add_option("--rules", opt->rules, "Kick rule table (default: DATA/kick_rules.json)");
  cmd->add_flag("--json", opt->json, "Print one JSON object");
  cmd->callback([opt, &exitCode] {
    if (log::looksLikeGcLog(opt->log)) {
      const auto gc = log::readGcLog(opt->log);
      if (!gc) {
        std::cerr << "replay inspect: " << gc.error() << "\n";
        exitCode = 1;
        return;
      }
      std::cout << (opt->json ? log::gcLogJson(*gc, opt->log) + "\n"
                              : log::formatGcLog(*gc, opt->log));
      return;
    }
    const auto rulesPath = opt->rules.empty() ? config::dataDir() / "kick_rules.json"
                                              : std::filesystem::path(opt->rules);
    const auto rules = log::KickRules::load(rulesPath);
    if (!rules) {
      std::cerr << "replay inspect: " << rules.error() << "\n";
      exitCode = 1;
      return;
    }
    const auto reader = log::LogReader::open(opt->log);
    if (!reader) {
      std::cerr << "replay inspect: " << reader.error() << "\n";
      exitCode = 1;
      return;
    }
    const log::LogSummary summary = log::summarizeLog(*reader, *rules);
    std::cout << (opt->json ? log::logSummaryJson(summary) + "\n" : log::formatLogSummary(summary));
  });
}

}  // namespace kicklab::cli
