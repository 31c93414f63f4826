// The back end's factors (Ceres automatic derivatives against numerical ones, and residuals of
// known errors) and the local bundle adjustment on a toy problem with a known answer.
#include <random>

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "lintel/tracking/factors.hpp"
#include "lintel/tracking/local_ba.hpp"
#include "pose_blocks.hpp"

namespace lintel::tracking {
namespace {

const CameraIntrinsics kCamera{640, 480, 525.0, 525.0, 319.5, 239.5, 5000.0};

using test::blocksOf;
using test::PoseBlocks;
using test::randomPose;

template <typename Cost>
void expectGradientsMatch(Cost* cost, const std::vector<const ceres::Manifold*>& manifolds,
                          const std::vector<double*>& parameters) {
  ceres::NumericDiffOptions options;
  const ceres::GradientChecker checker(cost, &manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(parameters.data(), 1e-6, &results)) << results.error_log;
}

TEST(TrackingFactors, ReprojectionDepthGradientsMatchNumerical) {
  std::mt19937 rng(11);
  ceres::EigenQuaternionManifold quaternion;
  for (int i = 0; i < 10; ++i) {
    const Pose T = randomPose(rng, 1.0, 0.5);
    PoseBlocks b = blocksOf(T);
    Eigen::Vector3d p = T * Eigen::Vector3d(0.3, -0.2, 2.0 + 0.1 * i);
    auto* cost = new ceres::AutoDiffCostFunction<ReprojectionDepthFactor, 3, 4, 3, 3>(
        new ReprojectionDepthFactor(kCamera, {310.0, 250.0}, 1.2, 2.1, 0.01));
    expectGradientsMatch(cost, {&quaternion, nullptr, nullptr}, {b.q.data(), b.t.data(), p.data()});
    delete cost;
  }
}

TEST(TrackingFactors, RelativePoseGradientsMatchNumerical) {
  std::mt19937 rng(12);
  ceres::EigenQuaternionManifold quaternion;
  for (int i = 0; i < 10; ++i) {
    const Pose Ti = randomPose(rng, 1.0, 0.5), Tj = randomPose(rng, 1.0, 0.5);
    PoseBlocks bi = blocksOf(Ti), bj = blocksOf(Tj);
    Matrix6d info = Matrix6d::Identity();
    info(0, 1) = info(1, 0) = 0.3;
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseFactor, 6, 4, 3, 4, 3>(
        new RelativePoseFactor(randomPose(rng, 0.2, 0.1), sqrtInformation(info)));
    expectGradientsMatch(cost, {&quaternion, nullptr, &quaternion, nullptr},
                         {bi.q.data(), bi.t.data(), bj.q.data(), bj.t.data()});
    delete cost;
  }
}

TEST(TrackingFactors, ReprojectionDepthResidualOfAKnownError) {
  // The point 2 m ahead of a camera at the origin, observed 3 px right and 2 px down of where
  // it projects, with a depth reading 5 cm short.
  const PoseBlocks b = blocksOf(Pose::Identity());
  const double p[3] = {0.0, 0.0, 2.0};
  const ReprojectionDepthFactor f(kCamera, {kCamera.cx + 3.0, kCamera.cy + 2.0}, 1.5, 1.95, 0.01);
  double r[3];
  ASSERT_TRUE(f(b.q.data(), b.t.data(), p, r));
  EXPECT_NEAR(r[0], -3.0 / 1.5, 1e-12);
  EXPECT_NEAR(r[1], -2.0 / 1.5, 1e-12);
  EXPECT_NEAR(r[2], 0.05 / 0.01, 1e-9);
  // Without depth the third residual is zero.
  const ReprojectionDepthFactor g(kCamera, {kCamera.cx, kCamera.cy}, 1.0, 0.0, 0.01);
  ASSERT_TRUE(g(b.q.data(), b.t.data(), p, r));
  EXPECT_EQ(r[2], 0.0);
}

TEST(TrackingFactors, RelativePoseResidualOfAKnownError) {
  // Measured: j is 1 m ahead of i. Actual: 1.1 m ahead and turned 0.2 rad about z.
  Pose measured = Pose::Identity();
  measured.translation() = Eigen::Vector3d(0, 0, 1.0);
  Pose Tj = measured;
  Tj.translation().z() = 1.1;
  Tj.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const PoseBlocks bi = blocksOf(Pose::Identity()), bj = blocksOf(Tj);
  const RelativePoseFactor f(measured, Matrix6d::Identity() * 2.0);
  double r[6];
  ASSERT_TRUE(f(bi.q.data(), bi.t.data(), bj.q.data(), bj.t.data(), r));
  EXPECT_NEAR(r[2], 2.0 * 0.1, 1e-12);
  EXPECT_NEAR(r[5], 2.0 * 2.0 * std::sin(0.1), 1e-12);
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  EXPECT_NEAR(r[3], 0.0, 1e-12);
}

TEST(TrackingFactors, SqrtInformationOfADegenerateMatrix) {
  Matrix6d info = Matrix6d::Zero();
  info.diagonal() << 4, 9, 0, 1, 0, 16;  // two free directions
  const Matrix6d S = sqrtInformation(info);
  EXPECT_LT((S.transpose() * S - info).cwiseAbs().maxCoeff(), 1e-12);
}

// Three keyframes see 60 points; the second and third start 5 cm and 2 degrees off, the
// points 2 cm off. With exact observations the adjustment returns the true poses and points.
TEST(LocalBundleAdjustment, RecoversAToyProblem) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.5, 1.5), z(1.5, 4.0);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Pose> truth = {
      Pose::Identity(),
      retract(Pose::Identity(), (Vector6d() << 0.3, 0, 0.1, 0, 0.1, 0).finished()),
      retract(Pose::Identity(), (Vector6d() << 0.6, 0.05, 0.15, 0.02, 0.2, 0).finished())};
  BaProblem problem;
  problem.camera = kCamera;
  problem.iterations = 30;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    problem.keyframe_ids.push_back(static_cast<int>(k));
    Vector6d off = Vector6d::Zero();
    if (k > 0) off << 0.05, -0.03, 0.04, 0.03, -0.02, 0.03;
    problem.poses.push_back(retract(truth[k], off));
    problem.fixed.push_back(k == 0);
  }
  std::vector<Eigen::Vector3d> points_truth;
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), z(rng));
    points_truth.push_back(p);
    problem.point_ids.push_back(i);
    problem.points.push_back(p + 0.02 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const Eigen::Vector3d p_cam = truth[k].inverse() * p;
      BaObservation o;
      o.keyframe = static_cast<int>(k);
      o.point = i;
      o.uv = kCamera.project(p_cam);
      o.depth = i % 2 ? p_cam.z() : 0.0;  // half the points without depth
      o.depth_sigma = 0.01;
      problem.observations.push_back(o);
    }
  }
  const BaResult r = solveBundleAdjustment(problem);
  ASSERT_TRUE(r.solved);
  EXPECT_LT(r.final_cost, 1e-8 * r.initial_cost);
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_LT(translationDistance(r.poses[k], truth[k]), 1e-5) << k;
    EXPECT_LT(rotationAngle(r.poses[k], truth[k]), 1e-6) << k;
  }
  for (std::size_t i = 0; i < points_truth.size(); ++i)
    EXPECT_LT((r.points[i] - points_truth[i]).norm(), 1e-5);
  EXPECT_TRUE(r.outliers.empty());
}

// An odometry factor alone moves the free keyframe to the measured relative pose.
TEST(LocalBundleAdjustment, OdometryFactorSetsTheRelativePose) {
  BaProblem problem;
  problem.camera = kCamera;
  problem.keyframe_ids = {0, 1};
  Pose measured =
      retract(Pose::Identity(), (Vector6d() << 0.1, 0.0, 0.05, 0.0, 0.08, 0.0).finished());
  problem.poses = {Pose::Identity(), Pose::Identity()};
  problem.fixed = {1, 0};
  problem.odometry.push_back({0, 1, measured, Matrix6d::Identity() * 1e4});
  // One point seen by the fixed keyframe only keeps the problem non-empty.
  problem.point_ids = {0};
  problem.points = {Eigen::Vector3d(0, 0, 2)};
  BaObservation o;
  o.uv = kCamera.project(Eigen::Vector3d(0, 0, 2));
  o.depth = 2.0;
  problem.observations = {o};
  problem.iterations = 20;
  const BaResult r = solveBundleAdjustment(problem);
  ASSERT_TRUE(r.solved);
  EXPECT_LT(translationDistance(r.poses[1], measured), 1e-6);
  EXPECT_LT(rotationAngle(r.poses[1], measured), 1e-6);
}

}  // namespace
}  // namespace lintel::tracking
