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

double StrategicPotential::value(const Vec2& p) const {
  const double dy2 = p.y() * p.y() / (sigmaY_ * sigmaY_);
  const double dxo = (p.x() - xOpp_) / sigmaX_;
  const double dxw = (p.x() + xOpp_) / (1.5 * sigmaX_);
  return -p.x() / xOpp_ - std::exp(-0.5 * (dxo * dxo + dy2)) + std::exp(-0.5 * (dxw * dxw + dy2));
}

void StrategicPotential::values(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                                Eigen::ArrayXd& out) const {
  const Eigen::ArrayXd dy2 = y.square() / (sigmaY_ * sigmaY_);
  const Eigen::ArrayXd dxo = (x - xOpp_) / sigmaX_;
  const Eigen::ArrayXd dxw = (x + xOpp_) / (1.5 * sigmaX_);
  out = -x / xOpp_ - (-0.5 * (dxo.square() + dy2)).exp() + (-0.5 * (dxw.square() + dy2)).exp();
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
