#pragma once
// Ball dynamics under rolling resistance (thesis eq. 3.1, 3.2, 3.11).

namespace kicklab::core {

/// Standard gravity (m/s²) as the thesis uses it.
inline constexpr double kGravity = 9.8062;

/// Distance (m) rolled after `t` seconds by a ball kicked with `v0` (m/s); constant after stop.
double rolledDistance(double v0, double t, double rollingResistance);
/// Time (s) until a ball kicked with `v0` (m/s) stops: v0 / (c_R g).
double stopTime(double v0, double rollingResistance);
/// Stopping distance (m): v0² / (2 c_R g); 0 for v0 <= 0.
double stopDistance(double v0, double rollingResistance);

}  // namespace kicklab::core
