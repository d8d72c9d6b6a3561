#pragma once
// The field view (QGraphicsView, scene units cm, +x to the opponent goal, +y up): the field,
// the robot's believed pose and ball at the start of the current event, the belief at the time
// cursor (lighter), and the current event's simulated samples of every action — coloured per
// action, marker shape per sample label, the chosen action opaque and the others faded. A
// legend beside it compares the logged decision with the replayed one.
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

class FieldView : public QWidget {
  Q_OBJECT

 public:
  /// Item data key 0 holds this for every sample marker.
  static constexpr int kSampleTag = 1;

  explicit FieldView(const core::FieldGeometry& field, QWidget* parent = nullptr);

  /// Shows an event (null clears) with its decision (may be null) and the logged best action.
  void setEvent(const db::KickEvent* event, const EventDecision* decision);
  /// The believed robot pose and ball at the cursor (nullopt hides them).
  void setBelief(const std::optional<core::Pose2D>& robot, const std::optional<core::Vec2>& ball);

  /// Number of sample markers in the scene.
  int sampleItemCount() const;
  QGraphicsScene* scene() const { return scene_; }

  /// Colour of an action's samples.
  static QColor actionColor(const std::string& action);

 protected:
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
};

}  // namespace kicklab::app
