#pragma once
// A fixed, elevated pinhole camera beside the field, as a GoPro on the stands sees it.

#include <Eigen/Core>

namespace kicklab::render {

class FieldCamera {
 public:
  /// Camera at `position` (field frame, m; z up) looking at `target`, image `width`×`height`
  /// pixels with horizontal field of view `hfovRad`.
  FieldCamera(Eigen::Vector3d position, Eigen::Vector3d target, int width, int height,
              double hfovRad);
  /// The default view of an SPL field: from the right side line's side, 5 m up.
  static FieldCamera standard(int width, int height);

  /// Image coordinates (pixels, origin top left) of a field point; false when behind the camera.
  bool project(const Eigen::Vector3d& p, double& u, double& v) const;
  /// Distance (m) from the camera to `p`, for sizing objects.
  double depth(const Eigen::Vector3d& p) const;
  double focal() const { return focal_; }

 private:
  Eigen::Vector3d position_, right_, up_, forward_;
  double focal_, cx_, cy_;
};

}  // namespace kicklab::render
