#pragma once
// Plane geometry in field coordinates: origin at the centre, +x towards the opponent goal,
// +y to the left, metres and radians.

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace kicklab::core {

using Vec2 = Eigen::Vector2d;

/// Wraps an angle into [-pi, pi).
inline double normalizeAngle(double a) {
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a < 0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

inline double degToRad(double deg) {
  return deg * std::numbers::pi / 180.0;
}
inline double radToDeg(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

/// A rigid pose: position (m) and heading (rad, counter-clockwise from +x).
struct Pose2D {
  Vec2 translation = Vec2::Zero();
  double rotation = 0.0;

  /// Maps a point given relative to this pose (robot frame) into the parent frame.
  Vec2 toGlobal(const Vec2& local) const {
    const double c = std::cos(rotation), s = std::sin(rotation);
    return translation + Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y());
  }
  /// Maps a point of the parent frame into this pose's frame.
  Vec2 toLocal(const Vec2& global) const {
    const Vec2 d = global - translation;
    const double c = std::cos(rotation), s = std::sin(rotation);
    return Vec2(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }
};

}  // namespace kicklab::core
