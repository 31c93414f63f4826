#include "lintel/tracking/frame_checks.hpp"

#include <algorithm>
#include <cmath>

namespace lintel::tracking {

namespace {

double median(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

bool isBlack(const cv::Mat& gray, double max_level) {
  if (gray.empty()) return true;
  std::size_t total = 0, bright = 0;
  for (int v = 0; v < gray.rows; v += 2) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(v);
    for (int u = 0; u < gray.cols; u += 2) {
      ++total;
      bright += row[u] >= max_level;
    }
  }
  return bright * 100 < total;
}

double validDepthFraction(const cv::Mat& depth) {
  if (depth.empty()) return 0.0;
  std::size_t total = 0, valid = 0;
  for (int v = 0; v < depth.rows; v += 4) {
    const float* row = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; u += 4) {
      ++total;
      valid += std::isfinite(row[u]) && row[u] > 0.0f;
    }
  }
  return total ? static_cast<double>(valid) / static_cast<double>(total) : 0.0;
}

DepthRatio depthRatio(const OrganisedCloud& ref, const Pose& T_cam_ref, const cv::Mat& depth,
                      const CameraIntrinsics& camera, int stride) {
  DepthRatio out;
  std::vector<double> logs;
  for (int v = 0; v < ref.height(); v += stride) {
    for (int u = 0; u < ref.width(); u += stride) {
      if (!ref.hasPoint(u, v)) continue;
      const Eigen::Vector3d q = T_cam_ref * ref.point(u, v).cast<double>();
      if (!(q.z() > 0.0)) continue;
      const Eigen::Vector2d uv = camera.project(q);
      const int x = static_cast<int>(std::lround(uv.x())),
                y = static_cast<int>(std::lround(uv.y()));
      if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) continue;
      const float z = depth.at<float>(y, x);
      if (std::isfinite(z) && z > 0.0f) logs.push_back(std::log(z / q.z()));
    }
  }
  out.samples = static_cast<int>(logs.size());
  if (logs.empty()) return out;
  const double m = median(logs);
  for (double& l : logs) l = std::abs(l - m);
  out.median = std::exp(m);
  out.log_mad = median(logs);
  return out;
}

}  // namespace lintel::tracking
