#include "lintel/core/camera.hpp"

#include <cmath>
#include <sstream>

namespace lintel {

bool CameraIntrinsics::isValid() const {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  return positive(fx) && positive(fy) && std::isfinite(cx) && std::isfinite(cy) &&
         positive(depth_scale) && width >= 0 && height >= 0;
}

namespace {

// "" when a focal length of f pixels across `size` pixels sees within the field-of-view bounds.
std::string fieldOfViewProblem(const char* name, double f, int size) {
  const double fov_deg = 2.0 * std::atan(size / (2.0 * f)) * 180.0 / M_PI;
  if (fov_deg >= CameraIntrinsics::kMinFovDeg && fov_deg <= CameraIntrinsics::kMaxFovDeg) return "";
  std::ostringstream msg;
  msg << name << " " << f << " gives a field of view of " << fov_deg << " degrees across " << size
      << " pixels (" << CameraIntrinsics::kMinFovDeg << " to " << CameraIntrinsics::kMaxFovDeg
      << " expected)";
  return msg.str();
}

// "" when principal point coordinate c lies on an image `size` pixels wide (or high).
std::string principalPointProblem(const char* name, double c, int width, int height) {
  const int size = name[1] == 'x' ? width : height;
  if (c >= -0.5 && c <= size - 0.5) return "";
  std::ostringstream msg;
  msg << name << " " << c << " is off the " << width << " x " << height << " image";
  return msg.str();
}

}  // namespace

std::string CameraIntrinsics::implausibility() const {
  if (!isValid()) return "fx, fy and depth_scale must be positive";
  for (const std::string& problem :
       {principalPointProblem("cx", cx, width, height),
        principalPointProblem("cy", cy, width, height), fieldOfViewProblem("fx", fx, width),
        fieldOfViewProblem("fy", fy, height)}) {
    if (!problem.empty()) return problem;
  }
  return "";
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
