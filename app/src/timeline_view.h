#pragma once
// Timelines on the video clock: one lane per robot log with its game-state bands as background,
// the whistles the robot heard as ticks and its kick events as blocks coloured by action; a time
// ruler with the whistles of the video's audio that the stored sync paired (a dashed line through
// every lane, so a lane's ticks sit on it when its clock is right); where a video recorded in
// chapters goes on in its next file (a blue mark on the ruler); the shared cursor.
// Click sets the cursor (on a block: jumps to that event); wheel zooms around the mouse;
// Shift+wheel or dragging with the right button scrolls. The view follows the cursor.
// GUI thread only; Session and TimeCursor must outlive it.

#include <QWidget>
#include <vector>

namespace kicklab::app {

class Session;
class TimeCursor;

/// A whistle on the timeline: one the robot of lane `lane` heard (its log time on its clock), or
/// (lane -1) one in the video's audio, from the stored sync anchors.
struct WhistleTick {
  int lane = -1;
  double videoS = 0.0;
};

class TimelineView : public QWidget {
  Q_OBJECT

 public:
  TimelineView(Session& session, TimeCursor& cursor, QWidget* parent = nullptr);

  void setCurrentEvent(int event);
  /// Length of the video (s); the scroll range.
  void setDuration(double seconds);
  /// Video times (s) where the next chapter file of the video begins (none for one file).
  void setChapterCuts(std::vector<double> seconds);
  const std::vector<double>& chapterCuts() const { return cuts_; }
  double viewBegin() const { return begin_; }
  double viewSpan() const { return span_; }
  /// Every whistle tick the timeline draws (visible or scrolled away): the lanes' in lane order,
  /// then the video's, each in time order; video whistles closer than 50 ms are one tick.
  std::vector<WhistleTick> whistleTicks() const;
  /// Session event index at a widget position, -1 for none.
  int eventAt(const QPoint& pos) const;
  /// The rectangle of robot log `lane`'s lane (widget coordinates). Lanes have a fixed height;
  /// the view is as tall as all of them (a scroll area shows part of it, Workspace).
  QRect laneRect(int lane) const;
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
  std::vector<double> cuts_;
  double begin_ = 0.0, span_ = 60.0;
  int dragX_ = 0;
  double dragBegin_ = 0.0;
};

}  // namespace kicklab::app
