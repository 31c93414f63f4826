#include "lintel/core/camera.hpp"

#include <cmath>

namespace lintel {

bool CameraIntrinsics::isValid() const {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  return positive(fx) && positive(fy) && std::isfinite(cx) && std::isfinite(cy) &&
         positive(depth_scale) && width >= 0 && height >= 0;
}

Eigen::Matrix3d CameraIntrinsics::K() const {
  Eigen::Matrix3d k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

CameraIntrinsics CameraIntrinsics::kinectDefault() {
  return CameraIntrinsics{640, 480, 525.0, 525.0, 319.5, 239.5, 5000.0};
}

}  // namespace lintel
