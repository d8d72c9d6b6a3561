#include <filesystem>
#include <iostream>
#include <vector>

#include "commands.h"
#include "created_files.h"
#include "kicklab/db/database.h"
#include "kicklab/pipeline/import.h"
#include "progress_bar.h"

namespace kicklab::cli {
void addImportCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string dir, db, group, event;
    bool quiet = false;
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("import", "Import a game folder (logs, videos, GameController logs)");
  cmd->add_option("GAME_DIR", opt->dir, "A game folder, or a folder of games")->required();
  cmd->add_option("--db", opt->db,
                  "KickLab database: a file (created when missing; a 0-byte file is initialised) "
                  "or a postgresql:// URI (an empty server database is initialised)")
      ->required()
      ->check(keptDatabase());
  cmd->add_option("--group", opt->group, "Group tag for reports, e.g. old/new or GO15/RC15");
  cmd->add_option("--event", opt->event, "Competition name (default: guessed from the name)");
  cmd->add_option("--threads", opt->threads,
                  "Threads reading the files (0: all cores); what is stored does not depend on it")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd->add_flag("--quiet,-q", opt->quiet, "No progress lines on stderr");
  cmd->callback([opt, &exitCode] {
    // The game folder is checked before the database is touched: a wrong folder never leaves
    // a new, empty database behind.
    if (auto games = pipeline::discoverGames(opt->dir); !games) {
      std::cerr << "replay import: " << games.error() << "\n";
      exitCode = 1;
      return;
    }
    const CreatedFiles created(opt->db);
    auto summary = [&]() -> core::Result<pipeline::ImportSummary> {
      auto db = db::Database::open(opt->db);
      if (!db) return core::Error{db.error()};
      pipeline::ImportOptions options;
      options.group = opt->group;
      options.event = opt->event;
      ProgressBar bar("import: reading", opt->quiet);
      options.threads = opt->threads;
      options.progress = [&bar](const pipeline::ImportProgress& p) {
        bar.update(p.files, p.totalFiles, p.bytes, p.totalBytes);
      };
      if (!opt->quiet)
        options.report = [&bar](const std::string& line) {
          bar.finish();
          std::cerr << line << "\n";
        };
      return pipeline::importGames(opt->dir, *db, options);
    }();  // the database is closed here, before a failed run removes what it created
    if (!summary) {
      created.remove();
      std::cerr << "replay import: " << summary.error() << "\n";
      exitCode = 1;
      return;
    }
    std::cout << "imported " << summary->games << " game(s): " << summary->robotLogs
              << " robot logs, " << summary->videos << " videos, " << summary->gcLogs
              << " GameController logs, " << summary->events << " events (" << summary->kicks
              << " kicks)";
    if (summary->skipped > 0) std::cout << "; skipped " << summary->skipped << " file(s)";
    if (!summary->problems.empty()) std::cout << "; " << summary->problems.size() << " problem(s)";
    std::cout << "\n";
    if (summary->skipped > 0) exitCode = 3;
  });
}

}  // namespace kicklab::cli
