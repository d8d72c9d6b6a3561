#include "video_worker.h"

#include <QElapsedTimer>
#include <vector>

#include "kicklab/video/frame_reader.h"

namespace kicklab::app {

namespace {
void releasePixels(void* info) {
  delete static_cast<std::shared_ptr<const std::vector<std::uint8_t>>*>(info);
}
}  // namespace

QImage toImage(const video::VideoFrame& frame) {
  if (!frame.rgb || frame.width <= 0 || frame.height <= 0) return {};
  auto* keep = new std::shared_ptr<const std::vector<std::uint8_t>>(frame.rgb);
  return QImage(frame.data(), frame.width, frame.height, frame.stride(), QImage::Format_RGB888,
                releasePixels, keep);
}

VideoWorker::VideoWorker() {
  qRegisterMetaType<kicklab::app::ShownFrame>();
  qRegisterMetaType<kicklab::app::VideoSource>();
}

VideoWorker::~VideoWorker() = default;

void VideoWorker::open(const QStringList& chapters) {
  reader_.reset();
  video::ReaderOptions options;
  options.cacheFrames = 48;
  options.prefetchFrames = 6;
  options.prefetchCapacity = 96;
  std::vector<std::string> files;
  for (const QString& c : chapters) files.push_back(c.toStdString());
  auto reader = video::FrameReader::openChapters(files, options);
  if (!reader) {
    emit failed(QString::fromStdString(reader.error()));
    return;
  }
  reader_ = std::make_unique<video::FrameReader>(std::move(*reader));
  VideoSource source;
  source.path = chapters.value(0);
  source.recording = reader_->recording();
  source.frameRate = reader_->info().frameRate;
  source.width = reader_->info().width;
  source.height = reader_->info().height;
  emit opened(source);
}

void VideoWorker::show(double videoSeconds, quint64 request) {
  if (!reader_ || request < newest_.load()) return;
  QElapsedTimer timer;
  timer.start();
  const auto& index = reader_->recording();
  std::int64_t n = index.frameAt(videoSeconds);
  if (n < 0) n = videoSeconds <= 0.0 ? 0 : index.frameCount() - 1;
  if (n < 0) return;
  auto frame = reader_->cursor() + 1 == n ? reader_->next() : reader_->frame(n);
  if (!frame) {
    emit failed(QString::fromStdString(frame.error()));
    return;
  }
  ShownFrame shown;
  shown.image = toImage(*frame);
  shown.number = frame->number;
  shown.time = frame->time;
  shown.request = request;
  shown.requestedAt = videoSeconds;
  shown.decodeMs = static_cast<double>(timer.nsecsElapsed()) / 1e6;
  emit frameReady(shown);
}

void VideoWorker::prefetch(const QVector<double>& videoSeconds) {
  if (!reader_) return;
  reader_->prefetch(std::vector<double>(videoSeconds.begin(), videoSeconds.end()));
}

}  // namespace kicklab::app
