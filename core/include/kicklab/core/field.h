#pragma once
// SPL field geometry, as the sample classifier and the collision model need it.
// Values are data: replay/ loads them from data/fields/*.json; the defaults are the SPL 2015 field.

#include <array>
#include <string>

#include "kicklab/core/geometry.h"

namespace kicklab::core {

/// A line segment (field coordinates, m).
struct Segment {
  Vec2 a;
  Vec2 b;
};

/// A circle (field coordinates, m).
struct Circle {
  Vec2 centre;
  double radius = 0.0;
};

/// The playing field. All lengths in metres. The opponent goal is at +xOpponentGoal.
struct FieldGeometry {
  std::string name = "spl2015";
  double xOpponentGoal = 4.5;   ///< x of the opponent ground (goal) line
  double ySideline = 3.0;       ///< y of the left side line
  double goalHalfWidth = 0.75;  ///< y of the left goal post's centre
  double goalDepth = 0.5;       ///< depth of the goal box behind the goal line
  double postRadius = 0.05;     ///< goal post radius
  double ballRadius = 0.05;     ///< ball radius

  double xOwnGoal() const { return -xOpponentGoal; }

  /// Back and side segments of both goals (6 segments): a ball crossing one stops there.
  std::array<Segment, 6> goalSegments() const;
  /// The four goal posts.
  std::array<Circle, 4> posts() const;
};

}  // namespace kicklab::core
