#include "lintel/tracking/features.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <opencv2/features2d.hpp>

namespace lintel::tracking {

int hammingDistance(const Descriptor& a, const Descriptor& b) {
  int bits = 0;
  for (int i = 0; i < 32; i += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a.data() + i, 8);
    std::memcpy(&y, b.data() + i, 8);
    bits += __builtin_popcountll(x ^ y);
  }
  return bits;
}

void FrameFeatures::buildGrid(int width, int height) {
  cols_ = std::max(1, (width + kCell - 1) / kCell);
  rows_ = std::max(1, (height + kCell - 1) / kCell);
  std::vector<int> cell_of(features.size());
  std::vector<int> count(static_cast<std::size_t>(cols_ * rows_) + 1, 0);
  for (std::size_t i = 0; i < features.size(); ++i) {
    const int cx = std::clamp(static_cast<int>(features[i].uv.x()) / kCell, 0, cols_ - 1);
    const int cy = std::clamp(static_cast<int>(features[i].uv.y()) / kCell, 0, rows_ - 1);
    cell_of[i] = cy * cols_ + cx;
    ++count[cell_of[i] + 1];
  }
  cell_start_.assign(count.size(), 0);
  for (std::size_t c = 1; c < count.size(); ++c) cell_start_[c] = cell_start_[c - 1] + count[c];
  cell_index_.assign(features.size(), 0);
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < features.size(); ++i)
    cell_index_[fill[cell_of[i]]++] = static_cast<int>(i);
}

void FrameFeatures::featuresNear(const Eigen::Vector2d& uv, double radius,
                                 std::vector<int>& out) const {
  out.clear();
  if (cell_start_.empty()) return;
  const int x0 = std::max(0, static_cast<int>(std::floor((uv.x() - radius) / kCell)));
  const int x1 = std::min(cols_ - 1, static_cast<int>(std::floor((uv.x() + radius) / kCell)));
  const int y0 = std::max(0, static_cast<int>(std::floor((uv.y() - radius) / kCell)));
  const int y1 = std::min(rows_ - 1, static_cast<int>(std::floor((uv.y() + radius) / kCell)));
  const double r2 = radius * radius;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const int c = cy * cols_ + cx;
      for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const int i = cell_index_[k];
        if ((features[i].uv - uv).squaredNorm() <= r2) out.push_back(i);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

int FrameFeatures::withDepth() const {
  return static_cast<int>(std::count_if(features.begin(), features.end(),
                                        [](const Feature& f) { return f.hasDepth(); }));
}

FeatureExtractor::FeatureExtractor(const CameraIntrinsics& camera, const TrackingOptions& options)
    : camera_(camera), options_(options) {
  // Detect more corners than kept, so that the grid can choose among them.
  orb_ = cv::ORB::create(options.orb_features * 2, static_cast<float>(options.orb_scale_factor),
                         options.orb_levels, 19, 0, 2, cv::ORB::FAST_SCORE, 31,
                         options.orb_fast_threshold);
  level_scale_.resize(static_cast<std::size_t>(options.orb_levels));
  for (int l = 0; l < options.orb_levels; ++l)
    level_scale_[l] = std::pow(options.orb_scale_factor, l);
}

FeatureExtractor::~FeatureExtractor() = default;

double FeatureExtractor::levelScale(int level) const {
  return level_scale_[static_cast<std::size_t>(std::clamp(level, 0, options_.orb_levels - 1))];
}

// Best-first within each grid cell up to an even share, then the best of the rest: features on
// a poster must not crowd out the few on a bare wall, which are what constrains the pose there.
std::vector<cv::KeyPoint> FeatureExtractor::spreadOverGrid(
    std::vector<cv::KeyPoint> keypoints) const {
  std::stable_sort(keypoints.begin(), keypoints.end(),
                   [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
                     if (a.response != b.response) return a.response > b.response;
                     if (a.pt.y != b.pt.y) return a.pt.y < b.pt.y;
                     return a.pt.x < b.pt.x;
                   });
  const int cell = options_.grid_cell_px;
  const int cols = (camera_.width + cell - 1) / cell, rows = (camera_.height + cell - 1) / cell;
  const std::size_t target = static_cast<std::size_t>(options_.orb_features);
  const int share = std::max(1, static_cast<int>(target) / std::max(1, cols * rows));
  std::vector<int> taken(static_cast<std::size_t>(cols * rows), 0);
  std::vector<char> chosen(keypoints.size(), 0);
  std::vector<cv::KeyPoint> out;
  out.reserve(target);
  for (std::size_t i = 0; i < keypoints.size() && out.size() < target; ++i) {
    const int cx = std::clamp(static_cast<int>(keypoints[i].pt.x) / cell, 0, cols - 1);
    const int cy = std::clamp(static_cast<int>(keypoints[i].pt.y) / cell, 0, rows - 1);
    if (taken[cy * cols + cx] >= share) continue;
    ++taken[cy * cols + cx];
    chosen[i] = 1;
    out.push_back(keypoints[i]);
  }
  for (std::size_t i = 0; i < keypoints.size() && out.size() < target; ++i) {
    if (!chosen[i]) out.push_back(keypoints[i]);
  }
  return out;
}

// The depth at the feature's pixel, or 0 when it is missing, out of range, or on a depth edge
// (a 3 x 3 neighbourhood spanning more than depth_edge_ratio of it): there a corner's depth
// belongs to the foreground or the background by chance.
double FeatureExtractor::depthAt(const cv::Mat& depth, const Eigen::Vector2d& uv) const {
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  if (u < 1 || v < 1 || u >= depth.cols - 1 || v >= depth.rows - 1) return 0.0;
  const float z = depth.at<float>(v, u);
  if (!(z >= options_.min_depth && z <= options_.max_depth)) return 0.0;
  float lo = z, hi = z;
  for (int dv = -1; dv <= 1; ++dv) {
    const float* row = depth.ptr<float>(v + dv);
    for (int du = -1; du <= 1; ++du) {
      const float zn = row[u + du];
      if (!(zn > 0.0f)) return 0.0;
      lo = std::min(lo, zn);
      hi = std::max(hi, zn);
    }
  }
  if (hi - lo > options_.depth_edge_ratio * z) return 0.0;
  return z;
}

FrameFeatures FeatureExtractor::extract(const cv::Mat& gray, const cv::Mat& depth) const {
  FrameFeatures out;
  std::vector<cv::KeyPoint> keypoints;
  orb_->detect(gray, keypoints);
  keypoints = spreadOverGrid(std::move(keypoints));
  cv::Mat descriptors;
  orb_->compute(gray, keypoints, descriptors);
  out.features.reserve(keypoints.size());
  out.descriptors.resize(keypoints.size());
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    Feature f;
    f.uv = {keypoints[i].pt.x, keypoints[i].pt.y};
    f.level = keypoints[i].octave;
    if (!depth.empty()) f.depth = depthAt(depth, f.uv);
    if (f.hasDepth()) f.p_cam = camera_.backProject(f.uv.x(), f.uv.y(), f.depth);
    std::memcpy(out.descriptors[i].data(), descriptors.ptr<std::uint8_t>(static_cast<int>(i)), 32);
    out.features.push_back(f);
  }
  out.buildGrid(camera_.width, camera_.height);
  return out;
}

}  // namespace lintel::tracking
