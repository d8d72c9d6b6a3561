#include "kicklab/core/ball.h"

#include <algorithm>

namespace kicklab::core {

double stopTime(double v0, double rollingResistance) {
  return v0 <= 0.0 ? 0.0 : v0 / (rollingResistance * kGravity);
}

double stopDistance(double v0, double rollingResistance) {
  return v0 <= 0.0 ? 0.0 : v0 * v0 / (2.0 * rollingResistance * kGravity);
}

double rolledDistance(double v0, double t, double rollingResistance) {
  const double tc = std::clamp(t, 0.0, stopTime(v0, rollingResistance));
  return v0 * tc - 0.5 * kGravity * rollingResistance * tc * tc;
}

}  // namespace kicklab::core
