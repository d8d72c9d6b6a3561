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
/// Zoom (issue 24): 1 = the whole frame fitted into the widget, up to kMaxZoom; the wheel zooms
/// around the pointer, zoomBy around the widget's centre, a double click or zoomFit goes back
/// to 1. The zoomed frame always covers as much of the widget as it can (no scrolling past its
/// edges).
class FrameWidget : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kMaxZoom = 8.0;
  explicit FrameWidget(QWidget* parent = nullptr);
  /// `number`: the frame's number (-1 for none), reported by painted().
  void setFrame(const QImage& image, const QString& caption, qint64 number = -1);
  const QImage& image() const { return image_; }
  QSize sizeHint() const override { return {800, 450}; }
  QSize minimumSizeHint() const override { return {160, 90}; }
  double zoom() const { return zoom_; }
  /// Multiplies the zoom by `factor` keeping the frame's point under `at` (widget coordinates)
  /// where it is.
  void zoomAround(QPointF at, double factor);
  void zoomFit();
  /// Where the frame is drawn (widget coordinates; larger than the widget when zoomed in).
  QRectF target() const;

 signals:
  /// Emitted at the end of every paint with the number of the frame drawn.
  void painted(qint64 number);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

 private:
  double fitScale() const;
  void clampCenter();

  double zoom_ = 1.0;
  QPointF center_;  ///< the frame's point (pixels) at the widget's centre
  QPoint dragFrom_;
  QPointF dragCenter_;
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
  /// Zoom keys (+, −, 0): around the frame's centre on screen.
  void zoomBy(double factor);
  void zoomFit();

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
