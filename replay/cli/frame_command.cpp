// `replay frame VIDEO (--frame N | --time SECONDS) --out FILE.png|FILE.ppm`: writes exactly that
// frame of the video at full size.

#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "kicklab/video/frame_reader.h"
#include "kicklab/video/image_file.h"
#include "kicklab/video/libav_log.h"

namespace kicklab::replay::cli {

void addFrameCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string video, out, indexCache;
    std::optional<std::int64_t> frame;
    std::optional<double> time;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("frame", "Write one exact video frame as PNG or PPM");
  cmd->add_option("VIDEO", opt->video, "Video file")->required();
  auto* byFrame = cmd->add_option("--frame", opt->frame, "Frame number (0 = first frame)");
  auto* byTime = cmd->add_option("--time", opt->time, "Video time in seconds from the first frame");
  byFrame->excludes(byTime);
  cmd->add_option("--out", opt->out, "Output image, .png or .ppm")->required();
  cmd->add_option("--index-cache", opt->indexCache, "Frame index cache file (built if stale)");
  cmd->callback([opt, &exitCode] {
    if (!opt->frame && !opt->time) {
      std::cerr << "replay frame: give --frame N or --time SECONDS\n";
      exitCode = 2;
      return;
    }
    video::setLibavLog(video::LibavLog::kErrors);
    video::ReaderOptions options;
    options.indexCachePath = opt->indexCache;
    auto reader = video::FrameReader::open(opt->video, options);
    if (!reader) {
      std::cerr << "replay frame: " << reader.error() << "\n";
      exitCode = 1;
      return;
    }
    auto frame = opt->frame ? reader->frame(*opt->frame) : reader->frameAtTime(*opt->time);
    if (!frame) {
      std::cerr << "replay frame: " << frame.error() << "\n";
      exitCode = 1;
      return;
    }
    if (auto written = video::writeImage(*frame, opt->out); !written) {
      std::cerr << "replay frame: " << written.error() << "\n";
      exitCode = 1;
      return;
    }
    const auto& e = reader->index().entry(frame->number);
    std::cout << "frame " << frame->number << " of " << reader->frameCount()
              << " (t = " << frame->time << " s, pts " << e.pts << " in "
              << reader->index().timeBaseNum() << "/" << reader->index().timeBaseDen() << ", "
              << frame->width << "x" << frame->height << ") -> " << opt->out << "\n";
  });
}

}  // namespace kicklab::replay::cli
