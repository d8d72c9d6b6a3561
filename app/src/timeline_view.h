#pragma once
// Timelines on the video clock: one lane per robot log with its game-state bands as background
// and its kick events as blocks coloured by action, a time ruler and the shared cursor.
// Click sets the cursor (on a block: jumps to that event); wheel zooms around the mouse;
// Shift+wheel or dragging with the right button scrolls. The view follows the cursor.
// GUI thread only; Session and TimeCursor must outlive it.

#include <QWidget>

namespace kicklab::app {

class Session;
class TimeCursor;

class TimelineView : public QWidget {
  Q_OBJECT

 public:
  TimelineView(Session& session, TimeCursor& cursor, QWidget* parent = nullptr);

  void setCurrentEvent(int event);
  /// Length of the video (s); the scroll range.
  void setDuration(double seconds);
  double viewBegin() const { return begin_; }
  double viewSpan() const { return span_; }
  /// Session event index at a widget position, -1 for none.
  int eventAt(const QPoint& pos) const;
  QSize sizeHint() const override;

 signals:
  void eventClicked(int event);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  double xOf(double t) const;
  double timeOf(double x) const;
  void clampView();
  void follow(double t);

  Session& session_;
  TimeCursor& cursor_;
  int current_ = -1;
  double duration_ = 60.0;
  double begin_ = 0.0, span_ = 60.0;
  int dragX_ = 0;
  double dragBegin_ = 0.0;
};

}  // namespace kicklab::app
