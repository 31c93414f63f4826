#include "lintel/perception/plane_segments.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "lintel/core/error.hpp"

namespace lintel::perception {

namespace {

std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t cellKey(std::int64_t x, std::int64_t y, std::int64_t z = 0) {
  constexpr std::int64_t kOffset = 1 << 20;
  return (static_cast<std::uint64_t>(x + kOffset) << 42) |
         (static_cast<std::uint64_t>(y + kOffset) << 21) | static_cast<std::uint64_t>(z + kOffset);
}

// Two unit vectors spanning the plane.
void planeBasis(const Eigen::Vector3d& n, Eigen::Vector3d& a, Eigen::Vector3d& b) {
  a = (std::abs(n.z()) < 0.9 ? n.cross(Eigen::Vector3d::UnitZ())
                             : n.cross(Eigen::Vector3d::UnitX()))
          .normalized();
  b = n.cross(a);
}

// Splits points on a plane into 8-connected clusters of occupied grid cells.
std::vector<Points> clusterOnPlane(const Points& points, const Plane& plane, double cell) {
  Eigen::Vector3d a, b;
  planeBasis(plane.n, a, b);
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
  cells.reserve(points.size());
  std::vector<std::pair<std::int64_t, std::int64_t>> coords(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = points[i].cast<double>();
    const auto cu = static_cast<std::int64_t>(std::floor(a.dot(p) / cell));
    const auto cv = static_cast<std::int64_t>(std::floor(b.dot(p) / cell));
    coords[i] = {cu, cv};
    cells[cellKey(cu, cv)].push_back(i);
  }
  std::unordered_map<std::uint64_t, int> label;
  std::vector<Points> clusters;
  for (const auto& [key, members] : cells) {
    if (label.contains(key)) continue;
    const int id = static_cast<int>(clusters.size());
    clusters.emplace_back();
    std::vector<std::uint64_t> stack = {key};
    label[key] = id;
    while (!stack.empty()) {
      const std::uint64_t k = stack.back();
      stack.pop_back();
      const auto& idx = cells[k];
      const auto [cu, cv] = coords[idx.front()];
      for (std::size_t i : idx) clusters[static_cast<std::size_t>(id)].push_back(points[i]);
      for (int du = -1; du <= 1; ++du) {
        for (int dv = -1; dv <= 1; ++dv) {
          const std::uint64_t nk = cellKey(cu + du, cv + dv);
          if ((du || dv) && cells.contains(nk) && !label.contains(nk)) {
            label[nk] = id;
            stack.push_back(nk);
          }
        }
      }
    }
  }
  return clusters;
}

double extentAlong(const Points& points, const Eigen::Vector3d& axis) {
  double lo = 1e300, hi = -1e300;
  for (const auto& p : points) {
    const double s = axis.dot(p.cast<double>());
    lo = std::min(lo, s), hi = std::max(hi, s);
  }
  return hi - lo;
}

}  // namespace

SemanticPoints extractSemanticPoints(const Frame& frame, const CameraIntrinsics& cam,
                                     const Pose& T_world_cam, const PerceptionOptions& options) {
  SemanticPoints out;
  const Eigen::Matrix3f R = T_world_cam.linear().cast<float>();
  const Eigen::Vector3f t = T_world_cam.translation().cast<float>();
  const float lo = static_cast<float>(options.min_range),
              hi = static_cast<float>(options.max_range);
  const bool labelled = frame.hasLabels();
  const float ifx = static_cast<float>(1.0 / cam.fx), ify = static_cast<float>(1.0 / cam.fy);
  for (int v = 0; v < frame.depth.rows; v += options.pixel_stride) {
    const float* depth = frame.depth.ptr<float>(v);
    const std::uint8_t* labels = labelled ? frame.labels.ptr<std::uint8_t>(v) : nullptr;
    for (int u = 0; u < frame.depth.cols; u += options.pixel_stride) {
      const float z = depth[u];
      if (!(z >= lo && z <= hi)) continue;
      const Eigen::Vector3f p_cam((u - static_cast<float>(cam.cx)) * z * ifx,
                                  (v - static_cast<float>(cam.cy)) * z * ify, z);
      const std::size_t cls =
          labelled ? std::min<std::size_t>(labels[u], kSemanticClassCount - 1) : 0;
      out.by_class[cls].push_back(R * p_cam + t);
    }
  }
  return out;
}

Points voxelDownsample(const Points& points, double voxel_size) {
  struct Acc {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    int count = 0;
  };
  std::unordered_map<std::uint64_t, Acc> voxels;
  voxels.reserve(points.size() / 4 + 16);
  const float inv = static_cast<float>(1.0 / voxel_size);
  for (const auto& p : points) {
    const auto key = cellKey(static_cast<std::int64_t>(std::floor(p.x() * inv)),
                             static_cast<std::int64_t>(std::floor(p.y() * inv)),
                             static_cast<std::int64_t>(std::floor(p.z() * inv)));
    Acc& a = voxels[key];
    a.sum += p;
    ++a.count;
  }
  Points out;
  out.reserve(voxels.size());
  for (const auto& [key, a] : voxels) out.push_back(a.sum / static_cast<float>(a.count));
  // Hash order is not stable across standard libraries; sort so that results are reproducible.
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  });
  return out;
}

Plane fitPlane(const Points& points) {
  if (points.size() < 3) throw DataError("a plane needs at least 3 points");
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p.cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return Plane::fromPointNormal(mean, eig.eigenvectors().col(0));
}

std::vector<PlaneSegment> extractPlanes(const Points& input, SemanticClass cls, int min_points,
                                        const PerceptionOptions& options, std::uint64_t seed,
                                        const Eigen::Vector3f& camera) {
  std::vector<PlaneSegment> segments;
  // Each point carries its own inlier threshold (in w of a Vector4f), from its range.
  std::vector<Eigen::Vector4f> remaining;
  remaining.reserve(input.size());
  for (const auto& p : input) {
    const float eps = static_cast<float>(options.ransac_epsilon + options.ransac_epsilon_per_m2 *
                                                                      (p - camera).squaredNorm());
    remaining.emplace_back(p.x(), p.y(), p.z(), eps);
  }
  std::uint64_t rng = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(cls);
  auto xyz = [](const Eigen::Vector4f& p) { return Eigen::Vector3f(p.head<3>()); };
  auto isInlier = [](const Plane& plane, const Eigen::Vector4f& p) {
    return std::abs(plane.signedDistance(p.head<3>().cast<double>())) < p.w();
  };
  for (int round = 0;
       round < options.max_planes_per_class && static_cast<int>(remaining.size()) >= min_points;
       ++round) {
    const std::size_t n = remaining.size();
    Plane best;
    std::size_t best_count = 0;
    int iterations = options.ransac_max_iterations;
    for (int it = 0; it < iterations; ++it) {
      const Eigen::Vector3f a = xyz(remaining[splitmix(rng) % n]);
      const Eigen::Vector3f b = xyz(remaining[splitmix(rng) % n]);
      const Eigen::Vector3f c = xyz(remaining[splitmix(rng) % n]);
      const Eigen::Vector3d normal = (b - a).cast<double>().cross((c - a).cast<double>());
      if (normal.norm() < 1e-9) continue;
      const Plane candidate = Plane::fromPointNormal(a.cast<double>(), normal);
      const Eigen::Vector3f nf = candidate.n.cast<float>();
      const float df = static_cast<float>(candidate.d);
      std::size_t count = 0;
      for (const auto& p : remaining) count += std::abs(nf.dot(p.head<3>()) + df) < p.w() ? 1 : 0;
      if (count > best_count) {
        best_count = count;
        best = candidate;
        // Adaptive stop: iterations for 99 % confidence of one all-inlier sample.
        const double w = static_cast<double>(count) / static_cast<double>(n);
        const double needed = std::log(0.01) / std::log(std::max(1e-12, 1.0 - w * w * w));
        iterations = std::min(options.ransac_max_iterations,
                              std::max(it + 1, static_cast<int>(std::ceil(needed))));
      }
    }
    if (static_cast<int>(best_count) < min_points) break;
    // Least-squares refinement on the inliers, then the final inlier set.
    Points inliers;
    for (const auto& p : remaining) {
      if (isInlier(best, p)) inliers.push_back(xyz(p));
    }
    best = fitPlane(inliers);
    inliers.clear();
    std::vector<Eigen::Vector4f> outliers;
    for (const auto& p : remaining) {
      if (isInlier(best, p))
        inliers.push_back(xyz(p));
      else
        outliers.push_back(p);
    }
    remaining = std::move(outliers);
    if (static_cast<int>(inliers.size()) < min_points) continue;
    Eigen::Vector3d a, b;
    planeBasis(best.n, a, b);
    for (Points& cluster : clusterOnPlane(inliers, best, options.cluster_cell)) {
      if (static_cast<int>(cluster.size()) < min_points) continue;
      // Both directions: a plane that only grazes other surfaces leaves thin strips of inliers.
      if (extentAlong(cluster, a) < options.min_cluster_extent ||
          extentAlong(cluster, b) < options.min_cluster_extent)
        continue;
      PlaneSegment s;
      s.cls = cls;
      s.plane = fitPlane(cluster);
      s.centroid = Eigen::Vector3d::Zero();
      for (const auto& p : cluster) s.centroid += p.cast<double>();
      s.centroid /= static_cast<double>(cluster.size());
      s.points = std::move(cluster);
      segments.push_back(std::move(s));
    }
  }
  return segments;
}

}  // namespace lintel::perception
