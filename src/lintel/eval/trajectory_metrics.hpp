#pragma once
// An estimated camera trajectory against a reference one, with the TUM RGB-D benchmark's
// definitions (docs/evaluation.md): poses associated by timestamp as associate.py does, the
// absolute trajectory error after a rigid alignment as evaluate_ate.py, and the relative pose
// error over a fixed time window as evaluate_rpe.py --fixed_delta --delta_unit s.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "lintel/core/pose.hpp"
#include "lintel/io/trajectory.hpp"

namespace lintel::eval {

struct TrajectoryOptions {
  double max_time_difference = 0.02;  ///< s; poses associate when their stamps differ by less
  double rpe_delta = 1.0;             ///< s; the window of the relative pose error
  std::size_t min_associated = 3;     ///< fewer associated poses is a DataError (no alignment)
};

/// One associated pose pair: indices into the estimated and the reference trajectory.
struct PoseAssociation {
  std::size_t estimated = 0;
  std::size_t reference = 0;
};

struct TrajectoryMetrics {
  std::size_t estimated_poses = 0;   ///< poses in the estimated trajectory
  std::size_t reference_poses = 0;   ///< poses in the reference trajectory
  std::size_t associated_poses = 0;  ///< pairs the ATE and RPE are computed over
  /// The rigid transform (no scale) that brings the estimate onto the reference.
  Pose T_ref_est = Pose::Identity();
  double ate_rmse = 0, ate_mean = 0, ate_median = 0, ate_max = 0;  ///< m, after alignment
  std::size_t rpe_pairs = 0;    ///< pose pairs rpe_delta apart; 0 when the overlap is shorter
  double rpe_trans_rmse = 0;    ///< m; RMSE of the translational error over rpe_delta
  double rpe_rot_rmse_deg = 0;  ///< degrees; RMSE of the rotational error over rpe_delta
};

/// Pairs of poses whose timestamps differ by less than `max_time_difference`, closest first,
/// each pose used at most once (TUM associate.py); sorted by the estimated timestamp.
std::vector<PoseAssociation> associateByTimestamp(const std::vector<io::StampedPose>& estimated,
                                                  const std::vector<io::StampedPose>& reference,
                                                  double max_time_difference);

/// The rigid transform T (rotation and translation, no scale) that minimises
/// sum |T * p_est[k] - p_ref[k]|^2 (Horn / Umeyama). Needs as many points on both sides.
Pose alignRigid(const std::vector<Eigen::Vector3d>& p_est,
                const std::vector<Eigen::Vector3d>& p_ref);

/// ATE and RPE of `estimated` against `reference`. Throws DataError naming both trajectories
/// (`estimated_name`, `reference_name`: file names in messages) when fewer than
/// options.min_associated poses associate.
TrajectoryMetrics evaluateTrajectory(const std::vector<io::StampedPose>& estimated,
                                     const std::vector<io::StampedPose>& reference,
                                     const TrajectoryOptions& options = {},
                                     const std::string& estimated_name = "estimated trajectory",
                                     const std::string& reference_name = "reference trajectory");

/// Reads two TUM trajectory files and evaluates them; read errors name the file at fault.
TrajectoryMetrics evaluateTrajectoryFiles(const std::filesystem::path& estimated,
                                          const std::filesystem::path& reference,
                                          const TrajectoryOptions& options = {});

/// The trajectory part of `lintel eval`: the map's trajectory against the simulator's.
struct MapTrajectoryMetrics {
  std::filesystem::path estimated;  ///< trajectory.txt beside the scene graph (lintel map)
  std::filesystem::path reference;  ///< groundtruth.txt beside the ground truth (simulate)
  std::string omitted;  ///< why nothing was evaluated (a file is absent); empty when evaluated
  TrajectoryMetrics metrics;
  /// report.json's tracking.frames_lost beside the scene graph; 0 when report.json or its
  /// tracking block is absent (the map ran on given poses: no frame could be lost).
  long frames_lost = 0;
  bool evaluated() const { return omitted.empty(); }
};

/// Evaluates trajectory.txt beside `scene_graph` against groundtruth.txt beside `ground_truth`.
/// An absent file is no error (`omitted` says which); a malformed one is, as in
/// evaluateTrajectoryFiles, and so is a tracking.frames_lost that is not a count.
MapTrajectoryMetrics evaluateMapTrajectory(const std::filesystem::path& scene_graph,
                                           const std::filesystem::path& ground_truth,
                                           const TrajectoryOptions& options = {});

/// The metrics under the keys of docs/evaluation.md (ate_rmse_m, rpe_trans_m, rpe_rot_deg, ...).
nlohmann::json trajectoryToJson(const TrajectoryMetrics& m);

}  // namespace lintel::eval
