#pragma once
// The rc15 preset of DESIGN.md §5, spelled out so that core's tests need no file I/O.

#include "kicklab/core/decision.h"

namespace kicklab::core::testing {

inline DecisionParams rc15() {
  DecisionParams p;
  p.name = "rc15";
  p.rollingResistance = 0.024;
  p.samples = 30;
  p.t0 = 0.85;
  p.t1 = 0.0;
  p.averaging = Averaging::All;
  p.kicks = {{ActionType::KickShort, 0.78, 0.15, 0.0, degToRad(10)},
             {ActionType::KickLong, 1.02, 0.15, 0.0, degToRad(10)},
             {ActionType::SidekickLeft, 0.75, 0.15, degToRad(85), degToRad(15)},
             {ActionType::SidekickRight, 0.75, 0.15, degToRad(-85), degToRad(15)}};
  return p;
}

inline WorldState stateAt(double x, double y, double rotDeg, double bx, double by) {
  WorldState s;
  s.robot.translation = {x, y};
  s.robot.rotation = degToRad(rotDeg);
  s.ball = {bx, by};
  return s;
}

}  // namespace kicklab::core::testing
