#include "kicklab/core/collision.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace kicklab::core {
namespace {

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Path parameter t in (0, 1] where start + t*d crosses segment s, or +inf.
double hitSegment(const Vec2& start, const Vec2& d, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double denom = cross(d, e);
  if (std::abs(denom) < 1e-12) return std::numeric_limits<double>::infinity();
  const Vec2 w = s.a - start;
  const double t = cross(w, e) / denom;
  const double u = cross(w, d) / denom;
  if (t <= 1e-9 || t > 1.0 || u < 0.0 || u > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

// Path parameter t in (0, 1] where start + t*d first comes within `radius` of `c`, or +inf.
// A path starting inside the circle is not stopped by it.
double hitCircle(const Vec2& start, const Vec2& d, const Vec2& c, double radius) {
  const Vec2 f = start - c;
  const double cc = f.squaredNorm() - radius * radius;
  if (cc <= 0.0) return std::numeric_limits<double>::infinity();
  const double a = d.squaredNorm();
  const double b = 2.0 * f.dot(d);
  const double disc = b * b - 4.0 * a * cc;
  if (a < 1e-18 || disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = (-b - std::sqrt(disc)) / (2.0 * a);
  if (t <= 0.0 || t > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace

ClippedTrajectory clipTrajectory(const Vec2& start, const Vec2& end, const FieldGeometry& field,
                                 std::span<const Circle> obstacles) {
  const Vec2 d = end - start;
  const double length = d.norm();
  if (length < 1e-12) return {end, Contact::None};

  double best = std::numeric_limits<double>::infinity();
  Contact contact = Contact::None;
  bool pastBallRadius = false;  // segments: the ball's centre stops one radius before the line

  // Goal frames and posts are near |x| = xOpponentGoal; test only the goal(s) a path can reach.
  // Skipped parts could only report t = +inf, so the first contact found is unchanged.
  const double reach = field.postRadius + field.ballRadius;
  const double clearX = field.xOpponentGoal - reach;
  const bool nearOpponent = std::max(start.x(), end.x()) >= clearX;
  const bool nearOwn = std::min(start.x(), end.x()) <= -clearX;
  if (nearOpponent || nearOwn) {
    const std::array<Segment, 6> segments = field.goalSegments();  // opponent 0..2, own 3..5
    const std::array<Circle, 4> posts = field.posts();             // opponent 0..1, own 2..3
    for (int side = 0; side < 2; ++side) {
      if (!(side == 0 ? nearOpponent : nearOwn)) continue;
      for (int k = 0; k < 3; ++k) {
        const double t = hitSegment(start, d, segments[3 * side + k]);
        if (t < best) {
          best = t;
          contact = Contact::GoalFrame;
          pastBallRadius = true;
        }
      }
    }
    for (int side = 0; side < 2; ++side) {
      if (!(side == 0 ? nearOpponent : nearOwn)) continue;
      for (int k = 0; k < 2; ++k) {
        const Circle& p = posts[2 * side + k];
        const double t = hitCircle(start, d, p.centre, p.radius + field.ballRadius);
        if (t < best) {
          best = t;
          contact = Contact::Post;
          pastBallRadius = false;
        }
      }
    }
  }
  for (const Circle& o : obstacles) {
    const double t = hitCircle(start, d, o.centre, o.radius + field.ballRadius);
    if (t < best) {
      best = t;
      contact = Contact::Obstacle;
      pastBallRadius = false;
    }
  }
  if (contact == Contact::None) return {end, Contact::None};
  if (pastBallRadius) best = std::max(0.0, best - field.ballRadius / length);
  return {start + best * d, contact};
}

}  // namespace kicklab::core
