// `replay frame VIDEO... (--frame N | --time SECONDS) --out FILE.png|FILE.ppm`: writes exactly
// that frame of the video at full size. Several files are the chapters of one recording, and the
// frame number or time is on its joined clock.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "kicklab/video/chapters.h"
#include "kicklab/video/frame_reader.h"
#include "kicklab/video/image_file.h"
#include "kicklab/video/libav_log.h"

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
    // What libav logs meanwhile is summarised in this command's own lines (libav_log.h).
    video::LibavCapture libavLog;
    const auto withLog = [&libavLog](const std::string& line) {
      const std::string said = libavLog.summary();
      return said.empty() || line.find("(libav: ") != std::string::npos ? line
                                                                        : line + " (" + said + ")";
    };
    std::vector<std::string> chapters = opt->videos;
    if (chapters.size() > 1) {
      const auto recordings = video::findRecordings(chapters);
      if (recordings.size() != 1) {
        std::cerr << "replay frame: these files are not the chapters of one recording (";
        for (size_t i = 0; i < recordings.size(); ++i)
          std::cerr << (i ? "; " : "")
                    << std::filesystem::path(recordings[i].front()).filename().string()
                    << (recordings[i].size() > 1 ? " + chapters" : "");
        std::cerr << "); see docs/formats.md, Video chapters\n";
        exitCode = 2;
        return;
      }
      chapters = recordings.front();
    }
    video::ReaderOptions options;
    options.indexCachePath = opt->indexCache;
    options.onProblem = [](const std::string& line) {
      std::cerr << "replay frame: warning: " << line << "\n";
    };
    auto reader = video::FrameReader::openChapters(chapters, options);
    if (!reader) {
      std::cerr << "replay frame: " << withLog(reader.error()) << "\n";
      exitCode = 1;
      return;
    }
    auto frame = opt->frame ? reader->frame(*opt->frame) : reader->frameAtTime(*opt->time);
    if (!frame) {
      std::cerr << "replay frame: " << withLog(frame.error()) << "\n";
      exitCode = 1;
      return;
    }
    if (auto written = video::writeImage(*frame, opt->out); !written) {
      std::cerr << "replay frame: " << written.error() << "\n";
      exitCode = 1;
      return;
    }
    if (libavLog.count() > 0)
      std::cerr << "replay frame: warning: " << chapters.front() << ": damaged video data skipped ("
                << libavLog.summary() << ")\n";
    const video::Recording& recording = reader->recording();
    const video::ChapterFrame at = recording.locate(frame->number);
    const video::Chapter& chapter = recording.chapters()[static_cast<size_t>(at.chapter)];
    const auto& e = chapter.index.entry(at.frame);
    std::cout << "frame " << frame->number << " of " << reader->frameCount() << " (";
    if (recording.chapterCount() > 1)
      std::cout << "chapter " << at.chapter + 1 << " of " << recording.chapterCount() << ": "
                << std::filesystem::path(chapter.path).filename().string() << " frame " << at.frame
                << ", ";
    std::cout << "t = " << frame->time << " s, pts " << e.pts << " in "
              << chapter.index.timeBaseNum() << "/" << chapter.index.timeBaseDen() << ", "
              << frame->width << "x" << frame->height << ") -> " << opt->out << "\n";
  });
}

}  // namespace kicklab::cli
