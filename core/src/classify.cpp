#include "kicklab/core/classify.h"

#include <array>
#include <cmath>

namespace kicklab::core {

std::string_view labelName(SampleLabel label) {
  static constexpr std::array<std::string_view, kSampleLabelCount> kNames{
      "INFIELD", "OPPOUT", "OWNOUT", "LEFTOUT", "RIGHTOUT", "GOALOPP", "GOALOWN", "COLLISION"};
  return kNames[static_cast<int>(label)];
}

SampleLabel classifyPosition(const Vec2& p, const FieldGeometry& field) {
  const double xg = field.xOpponentGoal;
  const bool betweenPosts = std::abs(p.y()) < field.goalHalfWidth;
  const bool inGoalDepth = std::abs(p.x()) <= xg + field.goalDepth;
  if (p.x() > xg) {
    if (betweenPosts) return inGoalDepth ? SampleLabel::GoalOpp : SampleLabel::Infield;
    return SampleLabel::OppOut;
  }
  if (p.x() < -xg) {
    if (betweenPosts) return inGoalDepth ? SampleLabel::GoalOwn : SampleLabel::Infield;
    return SampleLabel::OwnOut;
  }
  if (p.y() > field.ySideline) return SampleLabel::LeftOut;
  if (p.y() < -field.ySideline) return SampleLabel::RightOut;
  return SampleLabel::Infield;
}

SampleLabel classifySample(const ClippedTrajectory& t, const FieldGeometry& field) {
  if (t.contact == Contact::Obstacle) return SampleLabel::Collision;
  return classifyPosition(t.end, field);
}

}  // namespace kicklab::core
