#include "lintel/eval/trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <tuple>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "lintel/core/error.hpp"
#include "lintel/eval/matching.hpp"
#include "lintel/io/json_io.hpp"

namespace lintel::eval {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

std::vector<std::size_t> indicesByTimestamp(const std::vector<io::StampedPose>& poses) {
  std::vector<std::size_t> order(poses.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return poses[a].timestamp < poses[b].timestamp;
  });
  return order;
}

double rms(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return std::sqrt(sum / static_cast<double>(v.size()));
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// The median gap between consecutive distinct timestamps: one frame interval.
double medianFrameInterval(const std::vector<double>& stamps) {
  std::vector<double> gaps;
  for (std::size_t k = 1; k < stamps.size(); ++k) {
    if (stamps[k] > stamps[k - 1]) gaps.push_back(stamps[k] - stamps[k - 1]);
  }
  return median(gaps);
}

// Index of the stamp nearest to t in the sorted `stamps` (not empty).
std::size_t nearestStamp(const std::vector<double>& stamps, double t) {
  const auto it = std::lower_bound(stamps.begin(), stamps.end(), t);
  if (it == stamps.end()) return stamps.size() - 1;
  const std::size_t k = static_cast<std::size_t>(it - stamps.begin());
  if (k > 0 && t - stamps[k - 1] <= *it - t) return k - 1;
  return k;
}

struct AteErrors {
  Pose T_ref_est;
  std::vector<double> errors;  // m, per associated pose
};

AteErrors absoluteErrors(const std::vector<io::StampedPose>& estimated,
                         const std::vector<io::StampedPose>& reference,
                         const std::vector<PoseAssociation>& pairs) {
  std::vector<Eigen::Vector3d> p_est, p_ref;
  for (const auto& a : pairs) {
    p_est.push_back(estimated[a.estimated].T_world_cam.translation());
    p_ref.push_back(reference[a.reference].T_world_cam.translation());
  }
  AteErrors out{alignRigid(p_est, p_ref), {}};
  for (std::size_t k = 0; k < p_est.size(); ++k) {
    out.errors.push_back((out.T_ref_est * p_est[k] - p_ref[k]).norm());
  }
  return out;
}

struct RelativeErrors {
  std::vector<double> translation;  // m
  std::vector<double> rotation;     // rad
};

// evaluate_rpe.py's error of the motion from pose i to pose j: (E_i^-1 E_j) (R_i^-1 R_j)^-1,
// E estimated, R reference. Pose i pairs with the associated pose nearest to t_i + delta when
// that is within 3/4 of the median frame interval: a window is never a frame short or long, so
// a gap in the trajectory (or its end) drops the windows ending in it instead of stretching
// them, while irregular stamps (consecutive poses up to 1.5 intervals apart) keep every pair.
RelativeErrors relativeErrors(const std::vector<io::StampedPose>& estimated,
                              const std::vector<io::StampedPose>& reference,
                              const std::vector<PoseAssociation>& pairs, double delta) {
  std::vector<double> stamps;
  for (const auto& a : pairs) stamps.push_back(estimated[a.estimated].timestamp);
  const double tolerance = 0.75 * medianFrameInterval(stamps);
  RelativeErrors out;
  if (!(tolerance > 0.0)) return out;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const double target = stamps[i] + delta;
    const std::size_t j = nearestStamp(stamps, target);
    if (j <= i || std::abs(stamps[j] - target) > tolerance) continue;
    const Pose motion_est = estimated[pairs[i].estimated].T_world_cam.inverse() *
                            estimated[pairs[j].estimated].T_world_cam;
    const Pose motion_ref = reference[pairs[i].reference].T_world_cam.inverse() *
                            reference[pairs[j].reference].T_world_cam;
    const Pose error = motion_est * motion_ref.inverse();
    out.translation.push_back(error.translation().norm());
    out.rotation.push_back(Eigen::AngleAxisd(error.linear()).angle());
  }
  return out;
}

}  // namespace

std::vector<PoseAssociation> associateByTimestamp(const std::vector<io::StampedPose>& estimated,
                                                  const std::vector<io::StampedPose>& reference,
                                                  double max_time_difference) {
  const auto est_order = indicesByTimestamp(estimated);
  const auto ref_order = indicesByTimestamp(reference);
  // Every pair closer than the limit, found with a window sliding over the sorted references.
  std::vector<std::tuple<double, std::size_t, std::size_t>> candidates;
  std::size_t first = 0;
  for (const std::size_t e : est_order) {
    const double t = estimated[e].timestamp;
    while (first < ref_order.size() &&
           reference[ref_order[first]].timestamp <= t - max_time_difference) {
      ++first;
    }
    for (std::size_t k = first; k < ref_order.size(); ++k) {
      const double dt = std::abs(reference[ref_order[k]].timestamp - t);
      if (reference[ref_order[k]].timestamp >= t + max_time_difference) break;
      if (dt < max_time_difference) candidates.emplace_back(dt, e, ref_order[k]);
    }
  }
  // Closest first, each pose at most once (ties: the earlier estimated, then reference pose).
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> est_used(estimated.size(), false), ref_used(reference.size(), false);
  std::vector<PoseAssociation> pairs;
  for (const auto& [dt, e, r] : candidates) {
    if (est_used[e] || ref_used[r]) continue;
    est_used[e] = ref_used[r] = true;
    pairs.push_back({e, r});
  }
  std::sort(pairs.begin(), pairs.end(), [&](const PoseAssociation& a, const PoseAssociation& b) {
    return std::tie(estimated[a.estimated].timestamp, a.estimated) <
           std::tie(estimated[b.estimated].timestamp, b.estimated);
  });
  return pairs;
}

Pose alignRigid(const std::vector<Eigen::Vector3d>& p_est,
                const std::vector<Eigen::Vector3d>& p_ref) {
  if (p_est.size() != p_ref.size()) {
    throw DataError("alignRigid: " + std::to_string(p_est.size()) + " estimated and " +
                    std::to_string(p_ref.size()) + " reference points");
  }
  Eigen::Matrix3Xd src(3, p_est.size()), dst(3, p_ref.size());
  for (std::size_t k = 0; k < p_est.size(); ++k) {
    src.col(static_cast<Eigen::Index>(k)) = p_est[k];
    dst.col(static_cast<Eigen::Index>(k)) = p_ref[k];
  }
  Pose T_ref_est = Pose::Identity();
  T_ref_est.matrix() = Eigen::umeyama(src, dst, /*with_scaling=*/false);
  return T_ref_est;
}

TrajectoryMetrics evaluateTrajectory(const std::vector<io::StampedPose>& estimated,
                                     const std::vector<io::StampedPose>& reference,
                                     const TrajectoryOptions& options,
                                     const std::string& estimated_name,
                                     const std::string& reference_name) {
  const auto pairs = associateByTimestamp(estimated, reference, options.max_time_difference);
  if (pairs.size() < options.min_associated) {
    char dt[32];
    std::snprintf(dt, sizeof dt, "%g", options.max_time_difference);
    throw DataError(estimated_name + " and " + reference_name + ": only " +
                    std::to_string(pairs.size()) + " of " + std::to_string(estimated.size()) +
                    " estimated poses have a reference pose within " + dt + " s (need " +
                    std::to_string(options.min_associated) + ")");
  }
  TrajectoryMetrics m;
  m.estimated_poses = estimated.size();
  m.reference_poses = reference.size();
  m.associated_poses = pairs.size();
  const AteErrors ate = absoluteErrors(estimated, reference, pairs);
  m.T_ref_est = ate.T_ref_est;
  m.ate_rmse = rms(ate.errors);
  m.ate_mean = mean(ate.errors);
  m.ate_median = median(ate.errors);
  m.ate_max = *std::max_element(ate.errors.begin(), ate.errors.end());
  const RelativeErrors rpe = relativeErrors(estimated, reference, pairs, options.rpe_delta);
  m.rpe_pairs = rpe.translation.size();
  m.rpe_trans_rmse = rms(rpe.translation);
  m.rpe_rot_rmse_deg = rms(rpe.rotation) * kRadToDeg;
  return m;
}

TrajectoryMetrics evaluateTrajectoryFiles(const std::filesystem::path& estimated,
                                          const std::filesystem::path& reference,
                                          const TrajectoryOptions& options) {
  return evaluateTrajectory(io::readTumTrajectory(estimated), io::readTumTrajectory(reference),
                            options, estimated.string(), reference.string());
}

namespace {

// report.json's tracking.frames_lost, 0 when the file or the block is absent.
long framesLost(const std::filesystem::path& report_file) {
  if (!std::filesystem::exists(report_file)) return 0;
  const nlohmann::json report = io::readJson(report_file);
  if (!report.contains("tracking")) return 0;
  const nlohmann::json& tracking = report["tracking"];
  if (!tracking.is_object() || !tracking.contains("frames_lost")) {
    throw ParseError(where(report_file) + ": tracking has no frames_lost");
  }
  const nlohmann::json& lost = tracking["frames_lost"];
  if (!lost.is_number_integer() || lost.get<long>() < 0) {
    throw ParseError(where(report_file) + ": tracking.frames_lost must be a count, got " +
                     lost.dump());
  }
  return lost.get<long>();
}

}  // namespace

MapTrajectoryMetrics evaluateMapTrajectory(const std::filesystem::path& scene_graph,
                                           const std::filesystem::path& ground_truth,
                                           const TrajectoryOptions& options) {
  MapTrajectoryMetrics out;
  out.estimated = scene_graph.parent_path() / "trajectory.txt";
  out.reference = ground_truth.parent_path() / "groundtruth.txt";
  for (const auto& file : {out.estimated, out.reference}) {
    if (!std::filesystem::exists(file)) {
      out.omitted = "no " + file.string();
      return out;
    }
  }
  out.metrics = evaluateTrajectoryFiles(out.estimated, out.reference, options);
  out.frames_lost = framesLost(scene_graph.parent_path() / "report.json");
  return out;
}

nlohmann::json trajectoryToJson(const TrajectoryMetrics& m) {
  return {{"ate_rmse_m", m.ate_rmse},
          {"ate_mean_m", m.ate_mean},
          {"ate_median_m", m.ate_median},
          {"ate_max_m", m.ate_max},
          {"rpe_trans_m", m.rpe_trans_rmse},
          {"rpe_rot_deg", m.rpe_rot_rmse_deg},
          {"rpe_pairs", m.rpe_pairs},
          {"associated_poses", m.associated_poses},
          {"estimated_poses", m.estimated_poses},
          {"reference_poses", m.reference_poses}};
}

}  // namespace lintel::eval
