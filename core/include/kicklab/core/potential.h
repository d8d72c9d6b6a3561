#pragma once
// Potential fields over ball positions (lower is better): the strategic field of eq. 3.20–3.24,
// a precomputed grid (e.g. the grounded field of eq. 3.25) with bilinear interpolation, and the
// region of influence of eq. 3.26–3.27 added per teammate.

#include <memory>
#include <vector>

#include "kicklab/core/field.h"

namespace kicklab::core {

/// A scalar field over the plane (field coordinates, m). Implementations are immutable and
/// therefore safe to share between threads.
class PotentialField {
 public:
  virtual ~PotentialField() = default;
  /// Potential at `p` (dimensionless; lower is better).
  virtual double value(const Vec2& p) const = 0;
  /// Potentials of many points; the default calls value() per point.
  virtual void values(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, Eigen::ArrayXd& out) const;
};

/// Eq. 3.20: P(x) = -x/x_opp - N(x | (x_opp,0), diag(sx², sy²)) + N(x | (-x_opp,0), diag((1.5 sx)²,
/// sy²)).
class StrategicPotential final : public PotentialField {
 public:
  /// Defaults: sx = x_opp / 2, sy = y_sideline / 2.5 (2.25 m and 1.2 m on the SPL field).
  explicit StrategicPotential(const FieldGeometry& field);
  StrategicPotential(double xOpp, double sigmaX, double sigmaY);
  double value(const Vec2& p) const override;
  void values(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, Eigen::ArrayXd& out) const override;

 private:
  double xOpp_, sigmaX_, sigmaY_;
};

/// Values on a regular grid, bilinearly interpolated; points outside are clamped to the border.
class GridPotential final : public PotentialField {
 public:
  /// `values` is row-major, rows along y: values[iy * nx + ix] at (x0 + ix*step, y0 + iy*step).
  GridPotential(double x0, double y0, double step, int nx, int ny, std::vector<double> values);
  double value(const Vec2& p) const override;
  int nx() const { return nx_; }
  int ny() const { return ny_; }

 private:
  double x0_, y0_, step_;
  int nx_, ny_;
  std::vector<double> values_;
};

/// Parameters of a robot's region of influence (eq. 3.26).
struct InfluenceParams {
  double walkSpeed = 0.2;           ///< m/s
  double turnSpeed = 1.0471975512;  ///< rad/s (60°/s)
  double maxReach = 5.0;            ///< s
};

/// Eq. 3.27 for one robot at `pose`: time − max_reach inside the region, 0 outside.
double influence(const Pose2D& pose, const Vec2& p, const InfluenceParams& params);

/// A base field plus the region of influence of each teammate.
class InfluencedPotential final : public PotentialField {
 public:
  InfluencedPotential(std::shared_ptr<const PotentialField> base, std::vector<Pose2D> teammates,
                      InfluenceParams params);
  double value(const Vec2& p) const override;

 private:
  std::shared_ptr<const PotentialField> base_;
  std::vector<Pose2D> teammates_;
  InfluenceParams params_;
};

}  // namespace kicklab::core
