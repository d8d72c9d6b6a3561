#pragma once
// The one time cursor of the window, in video time (s from the video's first frame). Every
// view follows it; log times come from it through each log's clock (Session). GUI thread only.

#include <QObject>

namespace kicklab::app {

class TimeCursor : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;
  double time() const { return time_; }

 public slots:
  /// Moves the cursor (negative times clamp to 0); emits timeChanged when it moved.
  void setTime(double seconds);

 signals:
  void timeChanged(double seconds);

 private:
  double time_ = 0.0;
};

}  // namespace kicklab::app
