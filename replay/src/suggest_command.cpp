// `replay suggest`: label suggestions for every kick event from the logs' evidence.

#include <iostream>

#include "commands.h"
#include "kicklab/config/defaults.h"
#include "kicklab/config/presets.h"
#include "kicklab/config/suggestion_rules.h"
#include "kicklab/suggest/suggest.h"

namespace kicklab::cli {

void addSuggestCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string db, game, rules = config::kDefaultSuggestionRules, field = config::kDefaultField,
                          media;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "suggest",
      "Suggest the labels of every kick event from the robot logs and the GameController log "
      "(stored apart from people's labels, as annotator 'auto')");
  cmd->add_option("--db", opt->db,
                  "KickLab database (after import; sync for logs without a "
                  "GameController log)")
      ->required()
      ->check(keptDatabase());
  cmd->add_option("--game", opt->game, "only this game (name)");
  addMediaOption(cmd, opt->media);
  cmd->add_option("--rules", opt->rules, "suggestion rules: a name in the data folder or a file")
      ->capture_default_str();
  cmd->add_option("--field", opt->field, "field geometry: a name or a file")->capture_default_str();
  cmd->add_flag("--quiet", opt->quiet, "print only problems and the one-line total");
  cmd->callback([opt, &exitCode] {
    auto media = mediaLocator(opt->media);
    if (!media) {
      std::cerr << "replay suggest: " << media.error() << "\n";
      exitCode = kUsageExit;
      return;
    }
    auto rules = config::loadSuggestionRules(opt->rules);
    if (!rules) {
      std::cerr << "replay suggest: " << rules.error() << "\n";
      exitCode = 1;
      return;
    }
    auto field = config::loadField(opt->field);
    if (!field) {
      std::cerr << "replay suggest: " << field.error() << "\n";
      exitCode = 1;
      return;
    }
    auto db = db::Database::open(opt->db, openMode(db::OpenMode::kExisting));
    if (!db) {
      std::cerr << "replay suggest: " << db.error() << "\n";
      exitCode = 1;
      return;
    }
    suggest::SuggestOptions options;
    options.game = opt->game;
    options.media = &*media;
    options.report = [](const std::string& line) {
      std::cerr << "replay suggest: " << line << "\n";
    };
    auto summary = suggest::suggestGames(*db, options, *rules, *field);
    if (!summary) {
      std::cerr << "replay suggest: " << summary.error() << "\n";
      exitCode = 1;
      return;
    }
    const std::string text = suggest::formatSuggestSummary(*summary);
    std::cout << (opt->quiet ? text.substr(0, text.find('\n') + 1) : text);
    exitCode = summary->problems.empty() ? 0 : 3;
  });
}

}  // namespace kicklab::cli
