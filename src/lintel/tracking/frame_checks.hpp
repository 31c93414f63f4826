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

/// The frame's raw depth against the reference's geometry: the reference's points, moved into
/// the frame by the predicted T_cam_ref and projected, against the frame's depth at those
/// pixels. Independent of the frame's own depth scale (it only reads it), so a depth image in
/// the wrong unit shows as one consistent ratio; a wrong prediction scatters the ratios instead.
/// `median` is frame depth over predicted depth; `log_mad` the median absolute deviation of the
/// log ratios; `samples` 0 when nothing lines up.
struct DepthRatio {
  double median = 1.0;
  double log_mad = 0.0;
  int samples = 0;
};
DepthRatio depthRatio(const OrganisedCloud& ref, const Pose& T_cam_ref, const cv::Mat& depth,
                      const CameraIntrinsics& camera, int stride);

}  // namespace lintel::tracking
