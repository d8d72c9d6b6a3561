// The Media of media.h over kicklab_video (FFmpeg) and kicklab_render (Qt Gui): the module's
// (module.cpp) and the app's in-process one (in_process.h).

#include <filesystem>
#include <memory>
#include <utility>

#include "kicklab/media/in_process.h"
#include "kicklab/render/field_renderer.h"
#include "kicklab/render/offscreen_gui.h"
#include "kicklab/video/audio.h"
#include "kicklab/video/libav_log.h"
#include "kicklab/video/recording.h"
#include "write_frame.h"

namespace kicklab::media {
namespace {

class EncodedDemoVideo final : public DemoVideo {
 public:
  EncodedDemoVideo(video::VideoEncoder encoder, const video::EncoderSettings& settings,
                   const core::FieldGeometry& field)
      : encoder_(std::move(encoder)),
        settings_(settings),
        renderer_(field, settings.width, settings.height) {}

  base::Status addFrame(const core::sim::CycleSnapshot& cycle) override {
    const render::RgbFrame frame = renderer_.render(cycle);
    return encoder_.addFrame(frame.pixels, frame.bytesPerLine);
  }
  base::Status addAudio(const float* samples, std::size_t count) override {
    return encoder_.addAudio(samples, count);
  }
  base::Status nextChapter(const std::string& path) override {
    if (auto s = encoder_.finish(); !s) return s;
    auto next = video::VideoEncoder::open(path, settings_);
    if (!next) return base::Error{next.error()};
    encoder_ = std::move(*next);
    return base::Ok{};
  }
  base::Status finish() override { return encoder_.finish(); }

 private:
  video::VideoEncoder encoder_;
  video::EncoderSettings settings_;
  render::FieldRenderer renderer_;
};

class Module final : public Media {
 public:
  int interfaceVersion() const override { return kInterfaceVersion; }

  base::Result<video::VideoCheck> checkVideo(const std::string& path) const override {
    return video::checkVideo(path);
  }
  std::vector<std::vector<std::string>> findRecordings(
      const std::vector<std::string>& paths, std::vector<std::string>* notes) const override {
    return video::findRecordings(paths, notes);
  }
  std::vector<std::vector<std::string>> groupChapters(
      const std::vector<video::ChapterCandidate>& files,
      std::vector<std::string>* notes) const override {
    return video::groupChapters(files, notes);
  }
  std::optional<video::GoProName> goproName(const std::string& fileName) const override {
    return video::goproName(fileName);
  }
  base::Result<std::vector<video::WhistleOnset>> whistles(const std::vector<std::string>& chapters,
                                                          int sampleRate) const override {
    if (chapters.empty()) return base::Error{"no video file"};
    const auto decode = [&]() -> base::Result<video::AudioTrack> {
      if (chapters.size() == 1) return video::decodeAudioMono(chapters.front(), sampleRate);
      // The chapters' audio on the one clock of the recording: every chapter's whistles count.
      auto recording = video::openRecording(chapters);
      if (!recording) return base::Error{recording.error()};
      return video::decodeAudioMono(*recording, sampleRate);
    };
    auto audio = decode();
    if (!audio) return base::Error{audio.error()};
    auto coarse = video::detectWhistles(*audio);
    if (!coarse) return base::Error{chapters.front() + ": " + coarse.error()};
    return video::refineWhistleOnsets(*audio, std::move(*coarse));
  }
  FrameOutcome writeFrame(const FrameRequest& request) const override {
    return media::writeFrame(request);
  }
  base::Result<std::unique_ptr<DemoVideo>> openDemoVideo(
      const std::string& path, const video::EncoderSettings& settings,
      const core::FieldGeometry& field) const override {
    render::ensureOffscreenGui();  // the renderer's numbers need Qt's fonts
    auto encoder = video::VideoEncoder::open(path, settings);
    if (!encoder) return base::Error{encoder.error()};
    return std::unique_ptr<DemoVideo>(
        std::make_unique<EncodedDemoVideo>(std::move(*encoder), settings, field));
  }

  std::optional<std::string> shareBarChartPng(const render::ShareBarChart& chart) const override {
    return render::shareBarChartPng(chart);
  }
  std::optional<std::string> fieldDotsPng(const render::FieldDots& map) const override {
    return render::fieldDotsPng(map);
  }
  base::Status saveFieldHeatmap(const std::string& png, const std::string& title,
                                const core::FieldGeometry& field, const render::FieldGrid& grid,
                                double lo, double hi) const override {
    return render::saveFieldHeatmap(png, title, field, grid, lo, hi);
  }
  base::Status savePatchMaps(const std::string& png, const std::string& title,
                             const core::FieldGeometry& field,
                             const std::vector<render::PatchPanel>& panels, double patchSize,
                             const std::vector<render::LegendEntry>& legend) const override {
    return render::savePatchMaps(png, title, field, panels, patchSize, legend);
  }
  base::Status saveLineChart(const std::string& png, const std::string& title,
                             const std::string& xLabel, const std::string& yLabel,
                             const std::vector<double>& xs, const std::vector<double>& ys,
                             bool logX) const override {
    return render::saveLineChart(png, title, xLabel, yLabel, xs, ys, logX);
  }
};

}  // namespace

const Media& inProcessMedia() {
  static const Module module;
  return module;
}

}  // namespace kicklab::media
