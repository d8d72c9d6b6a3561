#include "video_controller.h"

#include <QCoreApplication>
#include <QEvent>
#include <algorithm>
#include <iterator>

#include "time_cursor.h"

namespace kicklab::app {

namespace {

// A decoded frame posted from the worker thread to the controller.
class FrameEvent : public QEvent {
 public:
  static QEvent::Type type() {
    static const auto t = static_cast<QEvent::Type>(QEvent::registerEventType());
    return t;
  }
  explicit FrameEvent(ShownFrame f) : QEvent(type()), frame(std::move(f)) {}
  ShownFrame frame;
};

}  // namespace

VideoController::VideoController(TimeCursor& cursor, QObject* parent)
    : QObject(parent), cursor_(cursor), worker_(new VideoWorker) {
  qRegisterMetaType<QVector<double>>();
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(this, &VideoController::requestOpen, worker_, &VideoWorker::open);
  connect(this, &VideoController::requestFrame, worker_, &VideoWorker::show);
  connect(this, &VideoController::requestPrefetch, worker_, &VideoWorker::prefetch);
  connect(worker_, &VideoWorker::opened, this, [this](const VideoSource& s) {
    source_ = s;
    open_ = true;
    emit sourceOpened();
    onCursor(cursor_.time());
  });
  // Runs on the worker thread: it only posts (thread-safe), at a priority above the GUI's own
  // queued work.
  connect(
      worker_, &VideoWorker::frameReady, this,
      [this](const ShownFrame& frame) {
        QCoreApplication::postEvent(this, new FrameEvent(frame), Qt::HighEventPriority);
      },
      Qt::DirectConnection);
  connect(worker_, &VideoWorker::failed, this, &VideoController::failed);
  connect(&cursor_, &TimeCursor::timeChanged, this, &VideoController::onCursor);
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(4);
  connect(&timer_, &QTimer::timeout, this, &VideoController::tick);
  thread_.start();
}

VideoController::~VideoController() {
  thread_.quit();
  thread_.wait();
}

void VideoController::open(const QStringList& chapters) {
  pause();
  open_ = false;
  current_ = {};
  requestedFrame_ = -1;
  emit requestOpen(chapters);
}

std::int64_t VideoController::frameAt(double t) const {
  const auto& index = source_.recording;
  if (index.frameCount() == 0) return -1;
  const std::int64_t n = index.frameAt(t);
  if (n >= 0) return n;
  return t <= 0.0 ? 0 : index.frameCount() - 1;
}

void VideoController::onCursor(double t) {
  if (!open_) return;
  if (!settingCursor_ && playing()) {
    playFrom_ = t;
    playClock_.restart();
  }
  const std::int64_t n = frameAt(t);
  if (n == requestedFrame_) return;
  requestedFrame_ = n;
  ++request_;
  requestClock_.restart();
  worker_->setNewestRequest(request_);
  emit requestFrame(source_.recording.timeOf(n), request_);
}

void VideoController::customEvent(QEvent* event) {
  if (event->type() == FrameEvent::type()) onFrame(static_cast<FrameEvent*>(event)->frame);
}

void VideoController::onFrame(const ShownFrame& frame) {
  if (frame.request < current_.request) return;
  current_ = frame;
  if (frame.request == request_) {
    const double ms = static_cast<double>(requestClock_.nsecsElapsed()) / 1e6;
    stats_.lastLatencyMs = ms;
    stats_.maxLatencyMs = std::max(stats_.maxLatencyMs, ms);
    stats_.sumLatencyMs += ms;
    ++stats_.latencies;
  }
  if (playing()) {
    ++stats_.shown;
    if (speed_ <= 1.0 && lastPlayedFrame_ >= 0 && frame.number > lastPlayedFrame_ + 1)
      stats_.dropped += frame.number - lastPlayedFrame_ - 1;
    lastPlayedFrame_ = frame.number;
  }
  emit frameShown(current_);
}

double slowerSpeed(double speed) {
  double s = kPlaybackSpeeds[0];
  for (double x : kPlaybackSpeeds)
    if (x < speed - 1e-9) s = x;
  return s;
}

double fasterSpeed(double speed) {
  double s = kPlaybackSpeeds[std::size(kPlaybackSpeeds) - 1];
  for (auto it = std::rbegin(kPlaybackSpeeds); it != std::rend(kPlaybackSpeeds); ++it)
    if (*it > speed + 1e-9) s = *it;
  return s;
}

void VideoController::setSpeed(double speed) {
  speed = std::clamp(speed, 0.1, 4.0);
  if (speed == speed_) return;
  if (playing()) {
    playFrom_ = cursor_.time();
    playClock_.restart();
  }
  speed_ = speed;
  emit speedChanged(speed_);
}

void VideoController::setLooping(bool on) {
  if (on == loop_) return;
  loop_ = on;
  emit loopingChanged(loop_);
}

void VideoController::setLoopWindow(double begin, double end) {
  loopBegin_ = std::max(0.0, begin);
  loopEnd_ = end;
}

void VideoController::prefetch(const QVector<double>& times) {
  if (open_) emit requestPrefetch(times);
}

void VideoController::play() {
  if (!open_ || playing()) return;
  double from = cursor_.time();
  if (loop_ && loopEnd_ > loopBegin_ && (from < loopBegin_ || from >= loopEnd_)) from = loopBegin_;
  playFrom_ = from;
  playClock_.start();
  lastPlayedFrame_ = -1;
  timer_.start();
  settingCursor_ = true;
  cursor_.setTime(from);
  settingCursor_ = false;
  emit playingChanged(true);
}

void VideoController::pause() {
  if (!playing()) return;
  timer_.stop();
  emit playingChanged(false);
}

void VideoController::togglePlay() {
  playing() ? pause() : play();
}

void VideoController::tick() {
  double t = playFrom_ + static_cast<double>(playClock_.nsecsElapsed()) / 1e9 * speed_;
  if (loop_ && loopEnd_ > loopBegin_ && t >= loopEnd_) {
    t = loopBegin_;
    playFrom_ = t;
    playClock_.restart();
    lastPlayedFrame_ = -1;
  }
  const double end = source_.recording.durationSeconds();
  if (t >= end) {
    pause();
    t = source_.recording.frameCount() > 0
            ? source_.recording.timeOf(source_.recording.frameCount() - 1)
            : 0;
  }
  settingCursor_ = true;
  cursor_.setTime(t);
  settingCursor_ = false;
}

void VideoController::stepFrames(int frames) {
  if (!open_ || source_.recording.frameCount() == 0) return;
  pause();
  const std::int64_t from =
      current_.number >= 0 && settled() ? current_.number : frameAt(cursor_.time());
  const std::int64_t n =
      std::clamp<std::int64_t>(from + frames, 0, source_.recording.frameCount() - 1);
  cursor_.setTime(source_.recording.timeOf(n));
}

void VideoController::stepSeconds(double seconds) {
  if (!open_) return;
  cursor_.setTime(std::max(0.0, cursor_.time() + seconds));
}

}  // namespace kicklab::app
