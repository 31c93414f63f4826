#pragma once
// Checks of a frame's content before tracking: black colour, missing depth, depth that
// disagrees with the map by a consistent factor.
#include <opencv2/core/mat.hpp>

#include "lintel/core/pose.hpp"
#include "lintel/tracking/dense.hpp"

namespace lintel::tracking {

/// True when 99 % of the (sampled) grey pixels are below `max_level`.
bool isBlack(const cv::Mat& gray, double max_level);

/// Fraction of pixels with a finite depth > 0 (sampled every 4th pixel).
double validDepthFraction(const cv::Mat& depth);

/// The frame's depth against the reference's, pixel by pixel where the predicted pose
/// (T_ref_cam) lines them up: the median ratio and how consistent it is (median absolute
/// deviation of the log ratio). `samples` 0 when nothing lines up.
struct DepthRatio {
  double median = 1.0;
  double log_mad = 0.0;
  int samples = 0;
};
DepthRatio depthRatio(const OrganisedCloud& ref, const Pose& T_ref_cam,
                      const std::vector<Eigen::Vector3d>& points_cam);

}  // namespace lintel::tracking
