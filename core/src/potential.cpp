#include "kicklab/core/potential.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kicklab::core {

void PotentialField::values(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                            Eigen::ArrayXd& out) const {
  out.resize(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) out[i] = value(Vec2(x[i], y[i]));
}

StrategicPotential::StrategicPotential(const FieldGeometry& field)
    : StrategicPotential(field.xOpponentGoal, field.xOpponentGoal / 2.0, field.ySideline / 2.5) {}

StrategicPotential::StrategicPotential(double xOpp, double sigmaX, double sigmaY)
    : xOpp_(xOpp), sigmaX_(sigmaX), sigmaY_(sigmaY) {}

namespace {

// Eq. 3.20 with precomputed reciprocals; inlined into both entry points.
inline double strategicValue(double x, double y, double xOpp, double sigmaX, double sigmaY) {
  const double negHalfInvSy2 = -0.5 / (sigmaY * sigmaY);
  const double invSx = 1.0 / sigmaX, invSxw = 1.0 / (1.5 * sigmaX), negInvXOpp = -1.0 / xOpp;
  const double dy2 = y * y * negHalfInvSy2;
  const double dxo = (x - xOpp) * invSx;
  const double dxw = (x + xOpp) * invSxw;
  return x * negInvXOpp - std::exp(-0.5 * dxo * dxo + dy2) + std::exp(-0.5 * dxw * dxw + dy2);
}

}  // namespace

// Reciprocals are multiplied rather than divided by: four divisions per point cost as much as
// the two exps.
double StrategicPotential::value(const Vec2& p) const {
  return strategicValue(p.x(), p.y(), xOpp_, sigmaX_, sigmaY_);
}

void StrategicPotential::values(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                                Eigen::ArrayXd& out) const {
  // One fused Eigen expression (no temporaries: each was a heap allocation at 30 points) so that
  // the exps run two or four points at a time; agrees with value() to a few ulp.
  const double negHalfInvSy2 = -0.5 / (sigmaY_ * sigmaY_);
  const double invSx = 1.0 / sigmaX_, invSxw = 1.0 / (1.5 * sigmaX_), negInvXOpp = -1.0 / xOpp_;
  out.resize(x.size());
  out = x * negInvXOpp -
        (-0.5 * ((x - xOpp_) * invSx).square() + y.square() * negHalfInvSy2).exp() +
        (-0.5 * ((x + xOpp_) * invSxw).square() + y.square() * negHalfInvSy2).exp();
}

GridPotential::GridPotential(double x0, double y0, double step, int nx, int ny,
                             std::vector<double> values)
    : x0_(x0), y0_(y0), step_(step), nx_(nx), ny_(ny), values_(std::move(values)) {
  if (nx < 2 || ny < 2 || step <= 0.0 || values_.size() != static_cast<size_t>(nx) * ny)
    throw std::invalid_argument("GridPotential: need nx, ny >= 2, step > 0 and nx*ny values");
}

double GridPotential::value(const Vec2& p) const {
  const double fx = std::clamp((p.x() - x0_) / step_, 0.0, nx_ - 1.0);
  const double fy = std::clamp((p.y() - y0_) / step_, 0.0, ny_ - 1.0);
  const int ix = std::min(static_cast<int>(fx), nx_ - 2);
  const int iy = std::min(static_cast<int>(fy), ny_ - 2);
  const double tx = fx - ix, ty = fy - iy;
  const auto at = [&](int i, int j) { return values_[static_cast<size_t>(j) * nx_ + i]; };
  return (1 - tx) * (1 - ty) * at(ix, iy) + tx * (1 - ty) * at(ix + 1, iy) +
         (1 - tx) * ty * at(ix, iy + 1) + tx * ty * at(ix + 1, iy + 1);
}

double influence(const Pose2D& pose, const Vec2& p, const InfluenceParams& params) {
  const Vec2 local = pose.toLocal(p);
  const double time = std::abs(std::atan2(local.y(), local.x())) / params.turnSpeed +
                      local.norm() / params.walkSpeed;
  return time < params.maxReach ? time - params.maxReach : 0.0;
}

InfluencedPotential::InfluencedPotential(std::shared_ptr<const PotentialField> base,
                                         std::vector<Pose2D> teammates, InfluenceParams params)
    : base_(std::move(base)), teammates_(std::move(teammates)), params_(params) {}

double InfluencedPotential::value(const Vec2& p) const {
  double v = base_->value(p);
  for (const Pose2D& t : teammates_) v += influence(t, p, params_);
  return v;
}

}  // namespace kicklab::core
