// `replay frame VIDEO... (--frame N | --time SECONDS) --out FILE.png|FILE.ppm`: writes exactly
// that frame of the video at full size. Several files are the chapters of one recording, and the
// frame number or time is on its joined clock.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "kicklab/media/media.h"

namespace kicklab::cli {

void addFrameCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::vector<std::string> videos;
    std::string out, indexCache;
    std::optional<std::int64_t> frame;
    std::optional<double> time;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("frame", "Write one exact video frame as PNG or PPM");
  cmd->add_option("VIDEO", opt->videos,
                  "Video file, or the chapter files of one recording (GoPro names, or by "
                  "creation time and duration; any order)")
      ->required();
  auto* byFrame = cmd->add_option("--frame", opt->frame, "Frame number (0 = first frame)");
  auto* byTime = cmd->add_option("--time", opt->time, "Video time in seconds from the first frame")
                     ->check(finiteTime());
  byFrame->excludes(byTime);
  cmd->add_option("--out", opt->out, "Output image, .png or .ppm")->required();
  cmd->add_option("--index-cache", opt->indexCache,
                  "Frame index cache FILE (built if missing, stale or damaged; chapters 2.. use "
                  "FILE-2, ...)");
  cmd->callback([opt, &exitCode] {
    if (!opt->frame && !opt->time) {
      std::cerr << "replay frame: give --frame N or --time SECONDS\n";
      exitCode = 2;
      return;
    }
    std::error_code ec;
    if (!opt->indexCache.empty() && std::filesystem::is_directory(opt->indexCache, ec)) {
      std::cerr << "replay frame: --index-cache " << opt->indexCache
                << ": is a directory; give the cache FILE (e.g. " << opt->indexCache
                << "/clip.kvidx)\n";
      exitCode = 2;
      return;
    }
    auto loaded = media::load();
    if (!loaded) {
      std::cerr << "replay frame: " << loaded.error() << "\n";
      exitCode = 1;
      return;
    }
    media::FrameRequest request;
    request.videos = opt->videos;
    request.out = opt->out;
    request.indexCache = opt->indexCache;
    request.frame = opt->frame;
    request.time = opt->time;
    request.onWarning = [](const std::string& line) {
      std::cerr << "replay frame: warning: " << line << "\n";
    };
    const media::FrameOutcome outcome = (*loaded)->writeFrame(request);
    if (outcome.exitCode != 0) {
      std::cerr << "replay frame: " << outcome.line << "\n";
      exitCode = outcome.exitCode;
      return;
    }
    std::cout << outcome.line << "\n";
  });
}

}  // namespace kicklab::cli
