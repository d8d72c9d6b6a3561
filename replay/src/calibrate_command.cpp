// `replay calibrate`: the suggestions' confidences measured against a person's labels, written
// into a copy of the suggestion rules (section "calibration").

#include <chrono>
#include <ctime>
#include <iostream>
#include <optional>

#include "commands.h"
#include "kicklab/base/input_file.h"
#include "kicklab/base/output_file.h"
#include "kicklab/config/defaults.h"
#include "kicklab/config/presets.h"
#include "kicklab/config/suggestion_rules.h"
#include "kicklab/suggest/calibrate.h"

namespace kicklab::cli {
namespace {

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%MZ", &tm);
  return text;
}

}  // namespace

void addCalibrateCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::vector<std::string> dbs;
    std::string annotator, out, game, media, rules = config::kDefaultSuggestionRules,
                                             field = config::kDefaultField;
    int minEvents = 20;
    double unknownBelow = 0.6;
    std::vector<std::string> notes;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Measure how often each kind of suggestion agrees with a person's labels and write the "
      "suggestion rules with those shares as their confidences");
  cmd->add_option("--db", opt->dbs,
                  "KickLab database holding the person's labels (read only; repeatable: the "
                  "events of every one count)")
      ->required()
      ->check(keptDatabase());
  cmd->add_option("--annotator", opt->annotator, "whose labels are the truth")->required();
  cmd->add_option("--out", opt->out, "the calibrated rules file to write")->required();
  cmd->add_option("--rules", opt->rules,
                  "the rules to calibrate (their thresholds are kept): a name in the data folder "
                  "or a file")
      ->capture_default_str();
  cmd->add_option("--game", opt->game, "only this game (name)");
  addMediaOption(cmd, opt->media);
  cmd->add_option("--field", opt->field, "field geometry: a name or a file")->capture_default_str();
  cmd->add_option("--min-events", opt->minEvents,
                  "a kind of suggestion with fewer events takes its label's and value's share")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--unknown-below", opt->unknownBelow,
                  "a kind that agrees less often than this is suggested as unknown")
      ->check(finiteRange(0, 1))
      ->capture_default_str();
  cmd->add_option("--note", opt->notes,
                  "a line for the file's record of where the numbers came from (repeatable)");
  cmd->add_flag("--quiet", opt->quiet, "print only problems and the one-line total");
  cmd->callback([opt, &exitCode] {
    const auto fail = [&](const std::string& message, int code) {
      std::cerr << "replay calibrate: " << message << "\n";
      exitCode = code;
    };
    auto media = mediaLocator(opt->media);
    if (!media) return fail(media.error(), kUsageExit);
    if (opt->annotator == db::kSuggestionAnnotator)
      return fail(std::string("--annotator: '") + db::kSuggestionAnnotator +
                      "' are the suggestions themselves; name the person whose labels are the "
                      "truth",
                  kUsageExit);
    const std::string rulesPath = config::suggestionRulesPath(opt->rules);
    auto rules = config::loadSuggestionRules(opt->rules);
    if (!rules) return fail(rules.error(), 1);
    auto rulesText = base::readInputFile(rulesPath, base::kConfigFileLimit, "rules file");
    if (!rulesText) return fail(rulesText.error(), 1);
    auto field = config::loadField(opt->field);
    if (!field) return fail(field.error(), 1);
    suggest::SuggestOptions options;
    options.game = opt->game;
    options.media = &*media;
    options.report = [](const std::string& line) {
      std::cerr << "replay calibrate: " << line << "\n";
    };
    std::optional<suggest::AgreementData> data;
    std::string dbList;
    for (const std::string& path : opt->dbs) {
      auto db = db::Database::open(path, openMode(db::OpenMode::kReadOnly));
      if (!db) return fail(db.error(), 1);
      auto one = suggest::measureAgreement(*db, options, *rules, *field, opt->annotator);
      if (!one) return fail(one.error(), 1);
      if (opt->dbs.size() > 1)
        for (std::string& g : one->games) g = path + ": " + g;
      if (data)
        suggest::addAgreement(*data, std::move(*one));
      else
        data = std::move(*one);
      dbList += (dbList.empty() ? "" : ", ") + path;
    }
    std::vector<std::string> source = {
        "replay calibrate " + utcNow() + ": the rules " +
            (rulesPath == opt->rules ? rulesPath : "'" + opt->rules + "' of the data folder") +
            " against the labels of '" + opt->annotator + "' in " + dbList,
        std::to_string(data->events) + " events of " + std::to_string(data->games.size()) +
            (data->games.size() == 1 ? " game: " : " games: ")};
    for (std::size_t i = 0; i < data->games.size(); ++i)
      source.back() += (i ? ", " : "") + data->games[i];
    for (const std::string& note : opt->notes) source.push_back(note);
    const auto calibration =
        suggest::fitCalibration(*data, opt->minEvents, opt->unknownBelow, std::move(source));
    auto text = suggest::withCalibration(*rulesText, calibration);
    if (!text) return fail(rulesPath + ": " + text.error(), 1);
    if (auto check = config::parseSuggestionRules(*text, opt->out); !check)
      return fail("internal error: the calibrated rules do not read back: " + check.error(), 1);
    if (auto s = base::writeOutputFile(opt->out, *text); !s) return fail(s.error(), 1);
    if (!opt->quiet) std::cout << suggest::formatCalibration(calibration);
    std::cout << "calibrated " << calibration.entries.size() << " kinds of suggestion from "
              << data->events << " events of " << data->games.size()
              << (data->games.size() == 1 ? " game" : " games") << " labeled by " << opt->annotator
              << "; wrote " << opt->out << "\n";
    exitCode = data->problems.empty() ? 0 : 3;
  });
}

}  // namespace kicklab::cli
