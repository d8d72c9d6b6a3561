#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "commands.h"
#include "kicklab/config/defaults.h"
#include "kicklab/config/presets.h"
#include "kicklab/demo/demo_game.h"
#include "kicklab/media/media.h"

namespace kicklab::cli {

void addDemoCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string out = "demo-out";
    std::uint64_t seed = 1;
    double minutes = 3.0;
    std::string size = "1280x720";
    std::string home, away = config::kBaselinePreset;
    std::string x264Preset = "ultrafast";
    std::string logStyle = "2015";
    std::string gcLog = "auto";
    int chapters = 1;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "demo", "Generate synthetic games: logs, GameController log, video with audio, truth.json");
  cmd->add_option("--out", opt->out, "Output folder (one sub-folder per game)")
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "Random seed")->capture_default_str()->check(noMinusSign());
  cmd->add_option("--minutes", opt->minutes, "PLAYING time per half (min)")
      ->capture_default_str()
      ->check(finiteRange(0.1, 60.0));
  cmd->add_option("--size", opt->size, "Video size WxH")->capture_default_str();
  cmd->add_option("--home", opt->home,
                  "Only one game, the home team deciding with this preset (default: two games, "
                  "legacy as 'old' and rc15 as 'new')");
  cmd->add_option("--away", opt->away, "Opponent preset for --home")->capture_default_str();
  cmd->add_option("--x264-preset", opt->x264Preset, "x264 speed preset")->capture_default_str();
  cmd->add_option("--log-style", opt->logStyle,
                  "Robot logging conventions: 2015 (GO15/RC15 code: no whistle percepts, states "
                  "from GameController packets) or 2019 (robots hear and log whistles)")
      ->capture_default_str()
      ->check(CLI::IsMember({"2015", "2019"}));
  cmd->add_option("--gc-log", opt->gcLog,
                  "GameController log: java (the text log of the Java program of RoboCup 2015, "
                  "whole seconds), gc3 (GameController 3 YAML) or auto (java for --log-style "
                  "2015, gc3 for 2019)")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "java", "gc3"}));
  cmd->add_option("--chapters", opt->chapters,
                  "Write each video as N GoPro chapter files (GH010042.MP4, GH020042.MP4, ...)")
      ->capture_default_str()
      ->check(CLI::Range(1, 99));
  cmd->callback([opt, &exitCode] {
    demo::DemoVideoSettings video;
    char tail = 0;
    if (std::sscanf(opt->size.c_str(), "%dx%d%c", &video.width, &video.height, &tail) != 2 ||
        video.width < 64 || video.height < 64 || video.width > 7680 || video.height > 4320 ||
        video.width % 2 || video.height % 2) {
      std::cerr << "replay demo: --size " << opt->size
                << ": expected even WxH from 64x64 to 7680x4320\n";
      exitCode = 2;
      return;
    }
    video.x264Preset = opt->x264Preset;
    video.chapters = opt->chapters;
    std::vector<demo::DemoGameSpec> games;
    if (opt->home.empty()) {
      auto d = demo::defaultDemoGames(opt->seed, opt->minutes, opt->logStyle, opt->gcLog);
      if (!d) {
        std::cerr << "replay demo: " << d.error() << "\n";
        exitCode = 1;
        return;
      }
      games = std::move(*d);
    } else {
      auto home = config::loadPreset(opt->home);
      auto away = config::loadPreset(opt->away);
      if (!home || !away) {
        std::cerr << "replay demo: " << (!home ? home.error() : away.error()) << "\n";
        exitCode = 1;
        return;
      }
      games.push_back({home->name + "-demo-half1", home->name, *home, *away, opt->seed,
                       opt->minutes, opt->logStyle, opt->gcLog});
    }
    // The video is drawn and encoded by the media module: without it nothing is written.
    if (auto loaded = media::load(); !loaded) {
      std::cerr << "replay demo: " << loaded.error() << "\n";
      exitCode = 1;
      return;
    }
    for (const auto& g : games) {
      const bool tty = isatty(fileno(stderr));
      auto status =
          demo::generateDemoGame(g, video, opt->out, [tty](const std::string& n, double f) {
            if (tty)
              std::fprintf(stderr, "\r%s: %3.0f %%", n.c_str(), 100 * f);
            else if (f >= 1.0)
              std::fprintf(stderr, "%s: done\n", n.c_str());
          });
      if (tty) std::fprintf(stderr, "\n");
      if (!status) {
        std::cerr << "replay demo: " << status.error() << "\n";
        exitCode = 1;
        return;
      }
      std::cout << (std::filesystem::path(opt->out) / g.name).string() << "\t" << g.group << "\n";
    }
  });
}

}  // namespace kicklab::cli
