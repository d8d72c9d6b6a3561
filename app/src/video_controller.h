#pragma once
// Drives the video from the time cursor: every cursor move asks the worker thread for the
// frame shown at that time; playback moves the cursor in real time × speed (0.1–4), optionally
// looping the current event's window. Frame steps are exact: they go through the video's frame
// index (the frame before/after the one at the cursor).
//
// Instrumented: frameShown() carries each frame; stats() counts shown and dropped frames
// during playback (at speed ≤ 1 every frame should be shown) and the latency from a cursor
// move to its frame being ready on the GUI thread.
//
// Frames come back from the worker as high-priority posted events, ahead of the repaints and
// layout requests a jump queues on the GUI thread, so the window's next paint already has the
// new frame (a prefetched frame is ready within a millisecond of the request).
//
// GUI thread only. Owns the worker thread; the destructor stops and joins it.

#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <QTimer>

#include "video_worker.h"

namespace kicklab::app {

class TimeCursor;

/// The playback speeds the speed control offers and `[` / `]` step through (× real time).
inline constexpr double kPlaybackSpeeds[] = {0.1, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0};
/// The next speed of kPlaybackSpeeds below / above `speed` (the slowest / fastest at the ends).
double slowerSpeed(double speed);
double fasterSpeed(double speed);

struct PlaybackStats {
  qint64 shown = 0;          ///< frames shown while playing
  qint64 dropped = 0;        ///< frames skipped while playing at speed ≤ 1
  double lastLatencyMs = 0;  ///< cursor move → frame ready, newest request
  double maxLatencyMs = 0;   ///< over all requests since resetStats()
  double sumLatencyMs = 0;
  qint64 latencies = 0;
};

class VideoController : public QObject {
  Q_OBJECT

 public:
  explicit VideoController(TimeCursor& cursor, QObject* parent = nullptr);
  ~VideoController() override;

  /// Opens a video's files (one, or the chapters of one recording in order) on the worker
  /// thread; sourceOpened() or failed() follows. Times and frame numbers are on its joined clock.
  void open(const QStringList& chapters);
  bool isOpen() const { return open_; }
  const VideoSource& source() const { return source_; }
  /// The frame on screen (null image before the first).
  const ShownFrame& current() const { return current_; }
  /// True once the newest request's frame is on screen.
  bool settled() const { return current_.request == request_; }

  bool playing() const { return timer_.isActive(); }
  double speed() const { return speed_; }
  void setSpeed(double speed);
  bool looping() const { return loop_; }
  void setLooping(bool on);
  /// The window playback loops over (video s); begin >= end disables it.
  void setLoopWindow(double begin, double end);
  double loopBegin() const { return loopBegin_; }
  double loopEnd() const { return loopEnd_; }

  /// Decodes the frames at these video times in the background (upcoming events).
  void prefetch(const QVector<double>& times);

  const PlaybackStats& stats() const { return stats_; }
  void resetStats() { stats_ = {}; }

 public slots:
  void play();
  void pause();
  void togglePlay();
  void stepFrames(int frames);
  void stepSeconds(double seconds);

 signals:
  void sourceOpened();
  void frameShown(const kicklab::app::ShownFrame& frame);
  void playingChanged(bool playing);
  void speedChanged(double speed);
  void loopingChanged(bool on);
  void failed(const QString& message);
  // To the worker (queued).
  void requestOpen(const QStringList& chapters);
  void requestFrame(double seconds, quint64 request);
  void requestPrefetch(const QVector<double>& times);

 private:
  void customEvent(QEvent* event) override;
  void onCursor(double t);
  void onFrame(const ShownFrame& frame);
  void tick();
  std::int64_t frameAt(double t) const;

  TimeCursor& cursor_;
  QThread thread_;
  VideoWorker* worker_;
  bool open_ = false;
  VideoSource source_;
  ShownFrame current_;
  quint64 request_ = 0;
  std::int64_t requestedFrame_ = -1;
  QElapsedTimer requestClock_;
  QTimer timer_;
  QElapsedTimer playClock_;
  double playFrom_ = 0.0;
  bool settingCursor_ = false;
  double speed_ = 1.0;
  bool loop_ = true;
  double loopBegin_ = 0.0, loopEnd_ = 0.0;
  qint64 lastPlayedFrame_ = -1;
  PlaybackStats stats_;
};

}  // namespace kicklab::app
