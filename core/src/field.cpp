#include "kicklab/core/field.h"

namespace kicklab::core {

std::array<Segment, 6> FieldGeometry::goalSegments() const {
  const double x0 = xOpponentGoal, x1 = xOpponentGoal + goalDepth, w = goalHalfWidth;
  return {{
      {{x1, -w}, {x1, w}},     // opponent goal back
      {{x0, w}, {x1, w}},      // opponent goal left side
      {{x0, -w}, {x1, -w}},    // opponent goal right side
      {{-x1, -w}, {-x1, w}},   // own goal back
      {{-x0, w}, {-x1, w}},    // own goal left side
      {{-x0, -w}, {-x1, -w}},  // own goal right side
  }};
}

std::array<Circle, 4> FieldGeometry::posts() const {
  const double x = xOpponentGoal, w = goalHalfWidth;
  return {
      {{{x, w}, postRadius}, {{x, -w}, postRadius}, {{-x, w}, postRadius}, {{-x, -w}, postRadius}}};
}

}  // namespace kicklab::core
