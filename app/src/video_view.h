#pragma once
// The video panel: the frame on screen (aspect-fit), frame number and time, and the playback
// controls (play/pause, speed out of kPlaybackSpeeds, loop the event window). Shows what
// VideoController delivers; it never decodes. None of its controls takes the keyboard focus
// (a click on them leaves the keys to the window's hotkeys). GUI thread only; the controller
// must outlive the view.

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QToolButton;

namespace kicklab::app {

class VideoController;
struct ShownFrame;

/// The frame on screen. Instrumented: painted() says which frame a paint put on screen.
class FrameWidget : public QWidget {
  Q_OBJECT

 public:
  using QWidget::QWidget;
  /// `number`: the frame's number (-1 for none), reported by painted().
  void setFrame(const QImage& image, const QString& caption, qint64 number = -1);
  const QImage& image() const { return image_; }
  QSize sizeHint() const override { return {800, 450}; }

 signals:
  /// Emitted at the end of every paint with the number of the frame drawn.
  void painted(qint64 number);

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage image_;
  QString caption_;
  qint64 number_ = -1;
};

class VideoView : public QWidget {
  Q_OBJECT

 public:
  explicit VideoView(VideoController& controller, QWidget* parent = nullptr);
  /// The image on screen (the last frame shown).
  const QImage& image() const;
  FrameWidget* frameWidget() const { return frame_; }
  /// "unsynced" or the sync method of the current event's log, shown over the video.
  void setSyncNote(const QString& note);

 private:
  void onFrame(const ShownFrame& frame);

  VideoController& controller_;
  FrameWidget* frame_;
  QToolButton* play_;
  QComboBox* speed_;
  QCheckBox* loop_;
  QLabel* position_;
  QString syncNote_;
};

}  // namespace kicklab::app
