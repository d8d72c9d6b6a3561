#pragma once
// The parts of KickLab that need FFmpeg or Qt Gui (video checks, whistles, frames, the demo's
// video, PNG charts), behind one interface in a module of their own (kicklab-media.so) that is
// loaded on first use (issue 28). A command that touches no video and draws no chart never maps
// FFmpeg or Qt: `replay --help`, `inspect`, `run`, `report` in Markdown/CSV/JSON start with
// only what they use.
//
// The module is found as $KICKLAB_MEDIA_MODULE when set and not empty, else as the first
// `lib/kicklab/kicklab-media.so` beside the running executable or up to three folders above it
// (an installed `<prefix>/bin/replay` finds `<prefix>/lib/kicklab/`, a build tree's
// `build/replay/replay` finds `build/lib/kicklab/`), as config::dataDir() finds the data. The
// module and the executables are built together; a module of another interface version is
// refused.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/base/result.h"
#include "kicklab/core/field.h"
#include "kicklab/core/sim/game.h"
#include "kicklab/render/charts.h"
#include "kicklab/render/report_charts.h"
#include "kicklab/video/chapters.h"
#include "kicklab/video/video_check.h"
#include "kicklab/video/video_encoder.h"
#include "kicklab/video/whistle_detector.h"

namespace kicklab::media {

/// Bumped whenever Media or a type it passes changes (3: VideoCheck::fromSampleTable).
inline constexpr int kInterfaceVersion = 3;

/// What `replay frame` asks for: one frame of a video (or of the chapters of one recording) by
/// number or by time, written as PNG or PPM.
struct FrameRequest {
  std::vector<std::string> videos;  ///< one file, or the chapters of one recording in any order
  std::string out;                  ///< .png or .ppm
  std::string indexCache;           ///< "" or the frame index cache FILE
  std::optional<std::int64_t> frame;
  std::optional<double> time;  ///< used when `frame` is not given
  std::function<void(const std::string&)> onWarning;
};

/// What became of a FrameRequest: exit code 0 with the line describing the written frame, 2 (the
/// files are not one recording) or 1 (unreadable, no such frame, cannot write) with the one-line
/// reason.
struct FrameOutcome {
  int exitCode = 0;
  std::string line;
};

/// The demo's match video: each cycle drawn by render::FieldRenderer and encoded with its sound.
class DemoVideo {
 public:
  virtual ~DemoVideo() = default;
  virtual base::Status addFrame(const core::sim::CycleSnapshot& cycle) = 0;
  virtual base::Status addAudio(const float* samples, std::size_t count) = 0;
  /// Finishes the current file and goes on in a new one (the next chapter), same settings.
  virtual base::Status nextChapter(const std::string& path) = 0;
  /// Finishes the current file.
  virtual base::Status finish() = 0;
};

/// Every call behaves as the function of video/ or render/ it names (see there).
class Media {
 public:
  virtual ~Media() = default;
  virtual int interfaceVersion() const = 0;

  virtual base::Result<video::VideoCheck> checkVideo(const std::string& path) const = 0;
  virtual std::vector<std::vector<std::string>> findRecordings(
      const std::vector<std::string>& paths, std::vector<std::string>* notes) const = 0;
  /// findRecordings() of files already probed (VideoCheck::candidate): nothing is opened.
  virtual std::vector<std::vector<std::string>> groupChapters(
      const std::vector<video::ChapterCandidate>& files, std::vector<std::string>* notes) const = 0;
  virtual std::optional<video::GoProName> goproName(const std::string& fileName) const = 0;
  /// The whistles of a video, or of the chapters of one recording on its joined clock: its audio
  /// decoded to mono at `sampleRate` Hz, video::detectWhistles, then refineWhistleOnsets.
  virtual base::Result<std::vector<video::WhistleOnset>> whistles(
      const std::vector<std::string>& chapters, int sampleRate) const = 0;
  virtual FrameOutcome writeFrame(const FrameRequest& request) const = 0;
  virtual base::Result<std::unique_ptr<DemoVideo>> openDemoVideo(
      const std::string& path, const video::EncoderSettings& settings,
      const core::FieldGeometry& field) const = 0;

  virtual std::optional<std::string> shareBarChartPng(const render::ShareBarChart& chart) const = 0;
  virtual std::optional<std::string> fieldDotsPng(const render::FieldDots& map) const = 0;
  virtual base::Status saveFieldHeatmap(const std::string& png, const std::string& title,
                                        const core::FieldGeometry& field,
                                        const render::FieldGrid& grid, double lo,
                                        double hi) const = 0;
  virtual base::Status savePatchMaps(const std::string& png, const std::string& title,
                                     const core::FieldGeometry& field,
                                     const std::vector<render::PatchPanel>& panels,
                                     double patchSize,
                                     const std::vector<render::LegendEntry>& legend) const = 0;
  virtual base::Status saveLineChart(const std::string& png, const std::string& title,
                                     const std::string& xLabel, const std::string& yLabel,
                                     const std::vector<double>& xs, const std::vector<double>& ys,
                                     bool logX) const = 0;
};

/// The module, loaded on the first call (thread-safe; never unloaded), or one line saying which
/// file could not be loaded and why. Every later call returns the same. After provide(), that
/// Media, and no module is loaded.
base::Result<const Media*> load();

/// Begins load() on a thread of its own and returns at once; a later load() waits for it (the
/// module maps FFmpeg's 136 libraries: about 50 ms, which a caller can spend on other work).
/// When the module's file is not there, load() is done here, and its error returned at once.
/// A caller that began it calls load() before it returns (so that the loading never outlasts
/// the work it was for; the thread is joined at exit at the latest).
base::Status loadInBackground();

/// Makes load() return `media` (in_process.h: a program that links FFmpeg and Qt itself). Call
/// before anything calls load().
void provide(const Media& media);

}  // namespace kicklab::media
