#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.h"
#include "kicklab/config/defaults.h"
#include "kicklab/config/presets.h"
#include "kicklab/db/database.h"
#include "kicklab/pipeline/replay_run.h"
#include "progress_bar.h"

namespace kicklab::cli {

void addRunCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string db, preset = config::kDefaultPreset, params, name, events = "kicks", out, game,
                    field = config::kDefaultField, media;
    bool overwrite = false, quiet = false;
    int threads = 0;
    std::uint64_t seed = 1;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "Replay the kick decision on every logged state");
  cmd->add_option("--db", opt->db, "KickLab database: a file or a postgresql:// URI")
      ->required()
      ->check(keptDatabase());
  auto* preset = cmd->add_option("--preset", opt->preset, "Preset name")->capture_default_str();
  cmd->add_option("--params", opt->params, "Preset JSON file")->excludes(preset);
  cmd->add_option("--events", opt->events, "kicks, all (kicks and turns) or decisions (frames)")
      ->check(CLI::IsMember({"kicks", "all", "decisions"}))
      ->capture_default_str();
  cmd->add_option("--threads", opt->threads, "Worker threads (0 = all cores)")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--seed", opt->seed, "Base seed")->capture_default_str()->check(noMinusSign());
  cmd->add_option("--game", opt->game, "Only this game");
  addMediaOption(cmd, opt->media);
  cmd->add_option("--field", opt->field, "Field geometry name or JSON file")->capture_default_str();
  cmd->add_option("--out", opt->out, "Also write every replayed state to FILE.csv or FILE.json");
  cmd->add_option("--name", opt->name,
                  "Store the results under this parameter-set name (default: the preset's)");
  cmd->add_flag("--quiet,-q", opt->quiet, "No progress lines on stderr");
  cmd->add_flag("--overwrite", opt->overwrite,
                "Replace stored results of the same name that this run changes");
  cmd->callback([opt, &exitCode] {
    const auto fail = [&exitCode](const std::string& m, int code = 1) {
      std::cerr << "replay run: " << m << "\n";
      exitCode = code;
    };
    auto media = mediaLocator(opt->media);
    if (!media) return fail(media.error(), kUsageExit);
    auto params = config::loadPreset(opt->params.empty() ? opt->preset : opt->params);
    if (!params) return fail(params.error());
    if (!opt->name.empty()) params->name = opt->name;
    auto field = config::loadField(opt->field);
    if (!field) return fail(field.error());
    auto db = db::Database::open(opt->db, openMode(db::OpenMode::kExisting));
    if (!db) return fail(db.error());
    pipeline::RunOptions o;
    o.params = *params;
    o.field = *field;
    o.events = opt->events == "all"         ? pipeline::EventSelection::All
               : opt->events == "decisions" ? pipeline::EventSelection::Decisions
                                            : pipeline::EventSelection::Kicks;
    o.threads = opt->threads > 0
                    ? opt->threads
                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    o.seed = opt->seed;
    o.game = opt->game;
    o.overwrite = opt->overwrite;
    o.media = &*media;
    // Without --out nothing needs every state at once: they stream.
    o.keepStates = !opt->out.empty();
    ProgressBar bar("run: replaying", opt->quiet, /*finalLine=*/false);
    const std::string unit =
        o.events == pipeline::EventSelection::Decisions ? "robot logs" : "states";
    o.progress = [&bar, unit](std::size_t done, std::size_t total) {
      bar.updateCount(done, total, unit);
    };
    pipeline::RunSummary summary;
    auto states = pipeline::replayRun(*db, o, summary);
    bar.finish();
    if (!states) return fail(states.error());
    if (!opt->out.empty())
      if (auto s = pipeline::writeRunOutput(opt->out, *states); !s) return fail(s.error());
    std::cout << pipeline::formatRunSummary(summary);
  });
}

}  // namespace kicklab::cli
