#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/eval/trajectory_metrics.hpp"

namespace lintel::eval {
namespace {

using io::StampedPose;
constexpr double kDeg = M_PI / 180.0;
constexpr double kRate = 30.0;  // Hz

Pose translation(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Pose rotationZ(double angle) { return Pose(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

// A hand-held-like curve: a rising helix, turning and tilting as it goes; `n` poses at 30 Hz.
std::vector<StampedPose> helix(int n) {
  std::vector<StampedPose> poses;
  for (int k = 0; k < n; ++k) {
    const double t = k / kRate;
    Pose T = translation(std::cos(0.5 * t), std::sin(0.5 * t), 0.2 * t);
    T.linear() = (Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(0.1 * t, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    poses.push_back({t, T});
  }
  return poses;
}

// A camera rising along its own optical axis z at 0.5 m/s, n poses at 30 Hz.
std::vector<StampedPose> rising(int n, double speed = 0.5) {
  std::vector<StampedPose> poses;
  for (int k = 0; k < n; ++k) poses.push_back({k / kRate, translation(0, 0, speed * k / kRate)});
  return poses;
}

TEST(TrajectoryMetrics, ARigidlyMovedCopyHasNoError) {
  const auto reference = helix(90);
  Pose T_other_world = translation(2.0, -1.0, 0.5);
  T_other_world.linear() =
      Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<StampedPose> estimated;
  for (const auto& p : reference) estimated.push_back({p.timestamp, T_other_world * p.T_world_cam});

  const TrajectoryMetrics m = evaluateTrajectory(estimated, reference);
  EXPECT_EQ(m.associated_poses, 90u);
  EXPECT_EQ(m.estimated_poses, 90u);
  EXPECT_EQ(m.reference_poses, 90u);
  EXPECT_LT(m.ate_rmse, 1e-9);
  EXPECT_LT(m.ate_max, 1e-9);
  EXPECT_TRUE(m.T_ref_est.isApprox(T_other_world.inverse(), 1e-9));
  // Pose i pairs with pose i + 30 (1 s later) while there is one: i = 0 .. 59.
  EXPECT_EQ(m.rpe_pairs, 60u);
  EXPECT_LT(m.rpe_trans_rmse, 1e-9);
  EXPECT_LT(m.rpe_rot_rmse_deg, 1e-6);
}

TEST(TrajectoryMetrics, AssociatesASparseJitteredEstimateByTimestamp) {
  // The estimate has every third reference stamp, 4 ms early or late (within 20 ms), and lives
  // in a world shifted by a constant: no error, 30 poses associated to the right references.
  const auto reference = helix(90);
  std::vector<StampedPose> estimated;
  for (int k = 0; k < 90; k += 3) {
    const double jitter = (k % 2 ? 0.004 : -0.004);
    estimated.push_back(
        {reference[k].timestamp + jitter, translation(5, 0, 0) * reference[k].T_world_cam});
  }
  const auto pairs = associateByTimestamp(estimated, reference, 0.02);
  ASSERT_EQ(pairs.size(), 30u);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_EQ(pairs[i].estimated, i);
    EXPECT_EQ(pairs[i].reference, 3 * i);
  }
  const TrajectoryMetrics m = evaluateTrajectory(estimated, reference);
  EXPECT_EQ(m.associated_poses, 30u);
  EXPECT_LT(m.ate_rmse, 1e-9);
  EXPECT_NEAR(m.T_ref_est.translation().x(), -5.0, 1e-9);
}

TEST(TrajectoryMetrics, AssociationIsClosestFirstOneToOneAndStrict) {
  const std::vector<StampedPose> est = {{1.00, Pose::Identity()}, {1.01, Pose::Identity()}};
  const std::vector<StampedPose> ref = {{1.008, Pose::Identity()}};
  const auto pairs = associateByTimestamp(est, ref, 0.02);
  ASSERT_EQ(pairs.size(), 1u);  // both are within 20 ms; the closer one (2 ms) takes it
  EXPECT_EQ(pairs[0].estimated, 1u);
  EXPECT_EQ(pairs[0].reference, 0u);
  // As associate.py: a difference equal to the limit does not associate (0.25 is exact).
  EXPECT_TRUE(
      associateByTimestamp({{0.0, Pose::Identity()}}, {{0.25, Pose::Identity()}}, 0.25).empty());
  EXPECT_EQ(associateByTimestamp({{0.0, Pose::Identity()}}, {{0.25, Pose::Identity()}}, 0.5).size(),
            1u);
}

TEST(TrajectoryMetrics, AConstantOffsetOnASubsetIsSharedOutByTheAlignment) {
  // Poses at the corners of a 2 m cube (centroid 0); the estimate moves two opposite corners
  // (their centroid is the cube's, so the best rotation stays the identity) by 0.1 m along x.
  // The alignment shifts everything back by the mean offset, 0.025 m: the two corners keep
  // 0.075 m of error, the six others get 0.025 m.
  std::vector<StampedPose> reference, estimated;
  int k = 0;
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {-1, 1}) {
        reference.push_back({static_cast<double>(k), translation(x, y, z)});
        const bool moved = x == y && y == z;
        estimated.push_back({static_cast<double>(k), translation(x + (moved ? 0.1 : 0.0), y, z)});
        ++k;
      }
  const TrajectoryMetrics m = evaluateTrajectory(estimated, reference);
  EXPECT_EQ(m.associated_poses, 8u);
  EXPECT_NEAR(m.ate_rmse, 0.1 * std::sqrt(0.25 * 0.75), 1e-9);
  EXPECT_NEAR(m.ate_mean, (6 * 0.025 + 2 * 0.075) / 8, 1e-9);
  EXPECT_NEAR(m.ate_median, 0.025, 1e-9);
  EXPECT_NEAR(m.ate_max, 0.075, 1e-9);
  EXPECT_TRUE(m.T_ref_est.isApprox(translation(-0.025, 0, 0), 1e-9));
}

TEST(TrajectoryMetrics, ARotationDriftShowsInTheRotationalRpeOnly) {
  // The estimate turns about the optical axis at 2 degrees per second while the camera rises
  // along that axis: positions are exact (ATE 0), each 1 s motion is 2 degrees off and has
  // the right translation.
  const auto reference = rising(90);
  std::vector<StampedPose> estimated;
  for (const auto& p : reference) {
    estimated.push_back({p.timestamp, p.T_world_cam * rotationZ(2.0 * kDeg * p.timestamp)});
  }
  const TrajectoryMetrics m = evaluateTrajectory(estimated, reference);
  EXPECT_LT(m.ate_rmse, 1e-9);
  EXPECT_EQ(m.rpe_pairs, 60u);
  EXPECT_NEAR(m.rpe_rot_rmse_deg, 2.0, 1e-6);
  EXPECT_LT(m.rpe_trans_rmse, 1e-9);
}

TEST(TrajectoryMetrics, AScaleDriftShowsInTheTranslationalRpeAndTheAte) {
  // 5 % too fast: over 1 s the estimate moves 0.525 m for 0.5 m. After the rigid alignment
  // (no scale) the error at time t is 0.025 m/s * (t - mean t): ATE RMSE 0.025 * std(t).
  const int n = 90;
  const auto reference = rising(n);
  const auto estimated = rising(n, 0.525);
  const TrajectoryMetrics m = evaluateTrajectory(estimated, reference);
  EXPECT_NEAR(m.rpe_trans_rmse, 0.025, 1e-9);
  EXPECT_LT(m.rpe_rot_rmse_deg, 1e-9);
  const double std_t = std::sqrt((n * n - 1) / 12.0) / kRate;  // of t_k = k / 30, k < n
  EXPECT_NEAR(m.ate_rmse, 0.025 * std_t, 1e-9);
  EXPECT_NEAR(m.ate_max, 0.025 * (n - 1) / 2.0 / kRate, 1e-9);
}

TEST(TrajectoryMetrics, TheRpeErrorIsEvaluateRpesEstimatedMotionTimesInverseReferenceMotion) {
  // Reference: up the z axis 1 m per second, no turn. Estimate: the right positions, but turned
  // 90 degrees about x from t = 1 s on. evaluate_rpe.py's error of a motion is
  // (E_i^-1 E_j) (R_i^-1 R_j)^-1, whose translation is t_e - R_e t_r:
  //   0 -> 1 s: motion (z, turned 90 deg): z - Rx(90) z = (0, 1, 1), |.| = sqrt 2, 90 deg;
  //   1 -> 2 s: motion (Rx(-90) z = (0, 1, 0), no turn): (0, 1, 0) - z, |.| = sqrt 2, 0 deg.
  // (The other order, (R_i^-1 R_j)^-1 (E_i^-1 E_j), would give 0 and sqrt 2: RMSE 1.)
  const Pose turned(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitX()));
  const std::vector<StampedPose> reference = {
      {0.0, Pose::Identity()}, {1.0, translation(0, 0, 1)}, {2.0, translation(0, 0, 2)}};
  const std::vector<StampedPose> estimated = {{0.0, Pose::Identity()},
                                              {1.0, translation(0, 0, 1) * turned},
                                              {2.0, translation(0, 0, 2) * turned}};
  const TrajectoryMetrics m = evaluateTrajectory(estimated, reference);
  EXPECT_EQ(m.rpe_pairs, 2u);
  EXPECT_NEAR(m.rpe_trans_rmse, std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(m.rpe_rot_rmse_deg, 90.0 / std::sqrt(2.0), 1e-9);
  EXPECT_LT(m.ate_rmse, 1e-9);  // the positions are right
}

TEST(TrajectoryMetrics, AnOverlapShorterThanTheWindowHasNoRpe) {
  const auto reference = rising(20);  // 0.63 s
  const TrajectoryMetrics m = evaluateTrajectory(reference, reference);
  EXPECT_EQ(m.associated_poses, 20u);
  EXPECT_EQ(m.rpe_pairs, 0u);
  EXPECT_EQ(m.rpe_trans_rmse, 0.0);
  // A 0.5 s window fits: poses 0 .. 4 pair with 15 .. 19.
  TrajectoryOptions half;
  half.rpe_delta = 0.5;
  EXPECT_EQ(evaluateTrajectory(reference, reference, half).rpe_pairs, 5u);
}

TEST(TrajectoryMetrics, AGapDropsTheWindowsThatWouldSpanItShorter) {
  // Poses 40 .. 49 are missing: a window from pose i lands in the gap for i = 10 .. 19 and those
  // pairs are dropped rather than measured over a shorter or longer time.
  auto reference = rising(90);
  reference.erase(reference.begin() + 40, reference.begin() + 50);
  const TrajectoryMetrics m = evaluateTrajectory(reference, reference);
  EXPECT_EQ(m.associated_poses, 80u);
  // Pairs (i, i + 30) for i in 0..59 whose ends both exist: i not in 40..49, i + 30 not in 40..49.
  EXPECT_EQ(m.rpe_pairs, 40u);
}

TEST(TrajectoryMetrics, TooFewAssociatedPosesIsADataErrorNamingBothFiles) {
  test::TempDir dir;
  test::writeText(dir / "est.txt", "1.0 0 0 0 0 0 0 1\n2.0 1 0 0 0 0 0 1\n3.5 2 0 0 0 0 0 1\n");
  test::writeText(dir / "gt.txt", "1.0 0 0 0 0 0 0 1\n2.01 1 0 0 0 0 0 1\n3.0 2 0 0 0 0 0 1\n");
  const std::string est = (dir / "est.txt").string(), gt = (dir / "gt.txt").string();
  test::expectErrorMentions<DataError>([&] { evaluateTrajectoryFiles(est, gt); },
                                       {est, gt, "only 2 of 3 estimated poses", "within 0.02 s"});
  // A wider association window finds all three (3.5 vs 3.0: 0.5 s).
  TrajectoryOptions wide;
  wide.max_time_difference = 0.6;
  EXPECT_EQ(evaluateTrajectoryFiles(est, gt, wide).associated_poses, 3u);
  test::expectErrorMentions<IoError>([&] { evaluateTrajectoryFiles(dir / "none.txt", gt); },
                                     {(dir / "none.txt").string()});
}

TEST(TrajectoryMetrics, AMapsTrajectoryIsFoundBesideItsFilesOrOmitted) {
  test::TempDir dir;
  const auto graph = dir / "map/scene_graph.json", truth = dir / "seq/ground_truth.json";
  test::writeText(graph, "{}");
  test::writeText(truth, "{}");
  MapTrajectoryMetrics m = evaluateMapTrajectory(graph, truth);
  EXPECT_FALSE(m.evaluated());
  EXPECT_EQ(m.omitted, "no " + (dir / "map/trajectory.txt").string());

  const std::string line = " 0 0 0 0 0 0 1\n";
  test::writeText(dir / "map/trajectory.txt", "0" + line + "1" + line + "2" + line);
  m = evaluateMapTrajectory(graph, truth);
  EXPECT_EQ(m.omitted, "no " + (dir / "seq/groundtruth.txt").string());

  test::writeText(dir / "seq/groundtruth.txt", "0" + line + "1" + line + "2" + line);
  m = evaluateMapTrajectory(graph, truth);
  ASSERT_TRUE(m.evaluated());
  EXPECT_EQ(m.metrics.associated_poses, 3u);
  EXPECT_EQ(m.frames_lost, 0);  // no report.json: the map ran on given poses

  test::writeText(dir / "map/report.json", R"({"format": "lintel-map-report", "frames": 3})");
  EXPECT_EQ(evaluateMapTrajectory(graph, truth).frames_lost, 0);  // no tracking block
  test::writeText(dir / "map/report.json", R"({"tracking": {"frames_lost": 4}})");
  EXPECT_EQ(evaluateMapTrajectory(graph, truth).frames_lost, 4);
  test::writeText(dir / "map/report.json", R"({"tracking": {"frames_lost": 1.5}})");
  test::expectErrorMentions<ParseError>([&] { evaluateMapTrajectory(graph, truth); },
                                        {(dir / "map/report.json").string(), "frames_lost", "1.5"});
}

TEST(TrajectoryMetrics, JsonCarriesTheDocumentedKeys) {
  const auto reference = rising(60);
  const nlohmann::json j = trajectoryToJson(evaluateTrajectory(rising(60, 0.525), reference));
  for (const char* key :
       {"ate_rmse_m", "ate_mean_m", "ate_median_m", "ate_max_m", "rpe_trans_m", "rpe_rot_deg",
        "rpe_pairs", "associated_poses", "estimated_poses", "reference_poses"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_NEAR(j["rpe_trans_m"].get<double>(), 0.025, 1e-9);
  EXPECT_EQ(j["associated_poses"].get<int>(), 60);
}

TEST(TrajectoryMetrics, AlignRigidRecoversARotationAndTranslation) {
  Pose T_ref_est = translation(0.3, -2.0, 1.0);
  T_ref_est.linear() =
      Eigen::AngleAxisd(2.5, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  std::vector<Eigen::Vector3d> p_est = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}};
  std::vector<Eigen::Vector3d> p_ref;
  for (const auto& p : p_est) p_ref.push_back(T_ref_est * p);
  EXPECT_TRUE(alignRigid(p_est, p_ref).isApprox(T_ref_est, 1e-9));
}

}  // namespace
}  // namespace lintel::eval
