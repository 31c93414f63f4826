#include "lintel/tracking/matching.hpp"

#include <algorithm>
#include <climits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace lintel::tracking {

namespace {

struct Candidate {
  int best = INT_MAX, second = INT_MAX, index = -1;
  void offer(int distance, int i) {
    if (distance < best) {
      second = best;
      best = distance;
      index = i;
    } else if (distance < second) {
      second = distance;
    }
  }
  bool passes(const TrackingOptions& o) const {
    return index >= 0 && best <= o.match_max_hamming &&
           (second == INT_MAX || best < o.match_ratio * second);
  }
};

// Keeps, per feature, the match with the smallest distance (first come on ties).
std::vector<Match> bestPerFeature(std::size_t features, const std::vector<Match>& all) {
  std::vector<int> best(features, -1);
  for (std::size_t i = 0; i < all.size(); ++i) {
    int& b = best[all[i].feature];
    if (b < 0 || all[i].distance < all[b].distance) b = static_cast<int>(i);
  }
  std::vector<Match> out;
  for (int b : best) {
    if (b >= 0) out.push_back(all[b]);
  }
  return out;
}

}  // namespace

std::vector<Match> searchByProjection(const FrameFeatures& frame, const std::vector<int>& points,
                                      const TrackerMap& map, const Pose& T_world_cam,
                                      const CameraIntrinsics& camera, double window_px,
                                      const TrackingOptions& o) {
  const Pose T_cam_world = T_world_cam.inverse();
  std::vector<Match> all;
  std::vector<int> near;
  for (int id : points) {
    const Eigen::Vector3d p = T_cam_world * map.points[id].p_world;
    if (!(p.z() > o.min_depth * 0.5)) continue;
    const Eigen::Vector2d uv = camera.project(p);
    if (uv.x() < 0 || uv.y() < 0 || uv.x() > camera.width - 1 || uv.y() > camera.height - 1)
      continue;
    frame.featuresNear(uv, window_px, near);
    Candidate c;
    for (int i : near) c.offer(hammingDistance(frame.descriptors[i], map.points[id].descriptor), i);
    if (c.passes(o)) all.push_back({c.index, id, c.best});
  }
  return bestPerFeature(frame.size(), all);
}

std::vector<Match> matchToKeyframe(const FrameFeatures& frame, const TrackerKeyframe& keyframe,
                                   const TrackerMap& map, const TrackingOptions& o) {
  std::vector<Match> all;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    Candidate c;
    for (std::size_t k = 0; k < keyframe.features.size(); ++k) {
      const int point = keyframe.point_of_feature[k];
      if (point < 0 || !map.points[point].alive) continue;
      c.offer(hammingDistance(frame.descriptors[i], keyframe.features.descriptors[k]),
              static_cast<int>(k));
    }
    if (c.passes(o))
      all.push_back({static_cast<int>(i), keyframe.point_of_feature[c.index], c.best});
  }
  // One feature per point as well: keep the closest feature of each point.
  std::stable_sort(all.begin(), all.end(), [](const Match& a, const Match& b) {
    return a.point != b.point ? a.point < b.point : a.distance < b.distance;
  });
  std::vector<Match> unique;
  for (const Match& m : all) {
    if (unique.empty() || unique.back().point != m.point) unique.push_back(m);
  }
  std::sort(unique.begin(), unique.end(),
            [](const Match& a, const Match& b) { return a.feature < b.feature; });
  return unique;
}

PnpResult solvePnp(const FrameFeatures& frame, const std::vector<Match>& matches,
                   const TrackerMap& map, const CameraIntrinsics& camera,
                   const TrackingOptions& o) {
  PnpResult out;
  if (matches.size() < 6) return out;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  object.reserve(matches.size());
  image.reserve(matches.size());
  for (const Match& m : matches) {
    const Eigen::Vector3d& p = map.points[m.point].p_world;
    object.emplace_back(p.x(), p.y(), p.z());
    const Eigen::Vector2d& uv = frame.features[m.feature].uv;
    image.emplace_back(uv.x(), uv.y());
  }
  const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  const bool ok = cv::solvePnPRansac(object, image, K, cv::noArray(), rvec, tvec, false,
                                     o.pnp_iterations, static_cast<float>(o.pnp_reprojection_px),
                                     0.99, inliers, cv::SOLVEPNP_AP3P);
  if (!ok || inliers.size() < 6) return out;
  cv::Matx33d R;
  cv::Rodrigues(rvec, R);
  Pose T_cam_world = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T_cam_world.linear()(r, c) = R(r, c);
    T_cam_world.translation()(r) = tvec.at<double>(r);
  }
  if (!T_cam_world.matrix().allFinite()) return out;
  out.ok = true;
  out.T_world_cam = T_cam_world.inverse();
  out.inliers = std::move(inliers);
  return out;
}

cv::Mat makeThumbnail(const cv::Mat& gray) {
  if (gray.empty()) return {};
  cv::Mat small, blurred, f;
  cv::resize(gray, small, cv::Size(40, 30), 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(small, blurred, cv::Size(3, 3), 1.0);
  blurred.convertTo(f, CV_32F);
  f -= cv::mean(f)[0];
  const double norm = cv::norm(f);
  if (norm > 1e-6)
    f /= norm;
  else
    f.setTo(0.0f);
  return f;
}

double thumbnailSimilarity(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty()) return 0.0;
  return a.dot(b);
}

}  // namespace lintel::tracking
