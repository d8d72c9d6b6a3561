#pragma once
// Owns the video::FrameReader on a worker thread. The GUI talks to it only through queued
// signals/slots, so decoding never blocks the GUI thread. Requests carry a number; a request
// older than the newest one is skipped unseen (scrubbing and playback never queue up work).
//
// Lifetime: create it without a parent, move it to its thread, delete it there (deleteLater
// before the thread quits). Errors are reported through failed(), never thrown.

#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QVector>
#include <atomic>
#include <cstdint>
#include <memory>

#include "kicklab/video/recording.h"
#include "kicklab/video/video_frame.h"

namespace kicklab::video {
class FrameReader;
}

namespace kicklab::app {

/// One decoded frame on its way to the screen.
struct ShownFrame {
  QImage image;              ///< RGB888, shares the decoder's pixels (no copy)
  qint64 number = -1;        ///< frame number (on the recording's joined clock)
  double time = 0.0;         ///< video time of the frame, s
  quint64 request = 0;       ///< the request it answers
  double requestedAt = 0.0;  ///< video time asked for, s
  double decodeMs = 0.0;     ///< time spent in the reader
};

/// Wraps a decoded frame as a QImage without copying its pixels.
QImage toImage(const video::VideoFrame& frame);

/// What the GUI needs to step frame-accurately: the recording's joined clock (one file, or
/// chapter files that form one clock; video/recording.h).
struct VideoSource {
  QString path;  ///< the first file
  video::Recording recording;
  double frameRate = 0.0;
  int width = 0, height = 0;
};

class VideoWorker : public QObject {
  Q_OBJECT

 public:
  VideoWorker();
  ~VideoWorker() override;

  /// Thread-safe: the newest request number; older pending requests are skipped.
  void setNewestRequest(quint64 request) { newest_.store(request); }

 public slots:
  /// Opens the chapter files of one recording, in recording order (or one file).
  void open(const QStringList& chapters);
  void show(double videoSeconds, quint64 request);
  void prefetch(const QVector<double>& videoSeconds);

 signals:
  void opened(const kicklab::app::VideoSource& source);
  void frameReady(const kicklab::app::ShownFrame& frame);
  void failed(const QString& message);

 private:
  std::unique_ptr<video::FrameReader> reader_;
  std::atomic<quint64> newest_{0};
};

}  // namespace kicklab::app

Q_DECLARE_METATYPE(kicklab::app::ShownFrame)
Q_DECLARE_METATYPE(kicklab::app::VideoSource)
