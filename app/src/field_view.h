#pragma once
// The field view (QGraphicsView, scene units cm, +x to the opponent goal, +y up): the field,
// the robot's believed pose and ball at the start of the current event, the belief at the time
// cursor (lighter), and the current event's simulated samples of every action — coloured per
// action, marker shape per sample label, the chosen action opaque and the others faded. A
// legend beside it compares the logged decision with the replayed one. Optionally (off by
// default) the other robots' beliefs at the cursor: each one's believed pose, labelled with its
// number, and its believed ball.
// GUI thread only.

#include <QWidget>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/core/field.h"
#include "kicklab/core/geometry.h"
#include "kicklab/db/records.h"
#include "sample_decision.h"

class QGraphicsScene;
class QGraphicsView;
class QGraphicsItem;
class QGraphicsItemGroup;
class QLabel;

namespace kicklab::app {

/// Another robot's belief at the cursor (field, m, rad).
struct OtherBelief {
  int player = 0;
  core::Pose2D robot;
  std::optional<core::Vec2> ball;
};

class FieldView : public QWidget {
  Q_OBJECT

 public:
  /// Item data key 0 holds this for every sample marker ...
  static constexpr int kSampleTag = 1;
  /// ... and these for the other robots' pose and ball (data key 1: their player number).
  static constexpr int kOtherRobotTag = 2;
  static constexpr int kOtherBallTag = 3;

  explicit FieldView(const core::FieldGeometry& field, QWidget* parent = nullptr);

  /// Shows an event (null clears) with its decision (may be null) and the logged best action.
  void setEvent(const db::KickEvent* event, const EventDecision* decision);
  /// The believed robot pose and ball at the cursor (nullopt hides them).
  void setBelief(const std::optional<core::Pose2D>& robot, const std::optional<core::Vec2>& ball);

  /// Whether other robots' beliefs are drawn; off hides them and ignores setOtherBeliefs().
  void setShowOthers(bool on);
  bool showsOthers() const { return showOthers_; }
  /// The other robots' beliefs at the cursor (replaces the previous ones).
  void setOtherBeliefs(const std::vector<OtherBelief>& others);

  /// Number of sample markers in the scene.
  int sampleItemCount() const;
  /// Number of scene items carrying data key 0 == `tag`.
  int itemCount(int tag) const;
  QGraphicsScene* scene() const { return scene_; }

  /// Zoom (issue 24): 1 = the whole field fitted; the wheel over the field zooms around the
  /// pointer (up to 8×), dragging pans, a double click fits again.
  double zoom() const { return zoom_; }
  void zoomAround(QPoint viewportPos, double factor);
  void zoomFit();

  /// Colour of an action's samples.
  static QColor actionColor(const std::string& action);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void drawField();
  QGraphicsItem* makeRobot(const core::Pose2D& pose, const QColor& color);

  core::FieldGeometry field_;
  QGraphicsScene* scene_;
  QGraphicsView* view_;
  QLabel* legend_;
  std::vector<QGraphicsItem*> eventItems_;  ///< owned by the scene; deleted on the next event
  QGraphicsItem* beliefRobot_ = nullptr;
  QGraphicsItem* beliefBall_ = nullptr;
  bool showOthers_ = false;
  double zoom_ = 1.0;
  std::vector<QGraphicsItem*> otherItems_;  ///< owned by the scene
};

}  // namespace kicklab::app
