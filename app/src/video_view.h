#pragma once
// The video panel: the frame on screen (aspect-fit), frame number and time, and the playback
// controls (play/pause, speed 0.1–4×, loop the event window). Shows what VideoController
// delivers; it never decodes. GUI thread only; the controller must outlive the view.

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QToolButton;

namespace kicklab::app {

class VideoController;
struct ShownFrame;

class FrameWidget : public QWidget {
 public:
  using QWidget::QWidget;
  void setFrame(const QImage& image, const QString& caption);
  const QImage& image() const { return image_; }
  QSize sizeHint() const override { return {800, 450}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QImage image_;
  QString caption_;
};

class VideoView : public QWidget {
  Q_OBJECT

 public:
  explicit VideoView(VideoController& controller, QWidget* parent = nullptr);
  /// The image on screen (the last frame shown).
  const QImage& image() const;
  /// "unsynced" or the sync method of the current event's log, shown over the video.
  void setSyncNote(const QString& note);

 private:
  void onFrame(const ShownFrame& frame);

  VideoController& controller_;
  FrameWidget* frame_;
  QToolButton* play_;
  QDoubleSpinBox* speed_;
  QCheckBox* loop_;
  QLabel* position_;
  QString syncNote_;
};

}  // namespace kicklab::app
