#include "field_camera.h"

#include <Eigen/Geometry>
#include <cmath>

namespace kicklab::render {

FieldCamera::FieldCamera(Eigen::Vector3d position, Eigen::Vector3d target, int width, int height,
                         double hfovRad)
    : position_(position),
      focal_((width / 2.0) / std::tan(hfovRad / 2.0)),
      cx_(width / 2.0),
      cy_(height / 2.0) {
  forward_ = (target - position).normalized();
  right_ = forward_.cross(Eigen::Vector3d::UnitZ()).normalized();
  up_ = right_.cross(forward_);
}

FieldCamera FieldCamera::standard(int width, int height) {
  return FieldCamera({0.0, -7.0, 4.6}, {0.0, 0.9, 0.0}, width, height, 1.42);
}

bool FieldCamera::project(const Eigen::Vector3d& p, double& u, double& v) const {
  const Eigen::Vector3d d = p - position_;
  const double z = d.dot(forward_);
  if (z < 0.1) return false;
  u = cx_ + focal_ * d.dot(right_) / z;
  v = cy_ - focal_ * d.dot(up_) / z;
  return true;
}

double FieldCamera::depth(const Eigen::Vector3d& p) const {
  return (p - position_).dot(forward_);
}

}  // namespace kicklab::render
