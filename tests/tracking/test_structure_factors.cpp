// The structural factors (walls, grounds, doors): Jacobians against numerical derivatives on the
// landmarks' manifold, residuals of known errors with their signs and units, and a toy box room
// where plane observations alone bring drifted keyframes back to their true poses.
#include <cmath>
#include <random>

#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "lintel/core/angles.hpp"
#include "lintel/tracking/local_ba.hpp"
#include "lintel/tracking/se3.hpp"
#include "lintel/tracking/structure_factors.hpp"
#include "pose_blocks.hpp"

namespace lintel::tracking {
namespace {

using test::blocksOf;
using test::PoseBlocks;
using test::randomPose;

Plane randomPlane(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Plane{Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized(), 2.0 * n(rng)};
}

// The landmark seen from the camera at T_world_cam (the exact measurement).
Plane inCamera(const Plane& world, const Pose& T_world_cam) {
  return Plane{T_world_cam.linear().transpose() * world.n,
               world.n.dot(T_world_cam.translation()) + world.d};
}

bool gradientsMatch(const ceres::CostFunction& cost,
                    const std::vector<const ceres::Manifold*>& manifolds,
                    std::vector<double*> parameters, std::string* log) {
  const ceres::NumericDiffOptions options;
  const ceres::GradientChecker checker(&cost, &manifolds, options);
  ceres::GradientChecker::ProbeResults results;
  const bool ok = checker.Probe(parameters.data(), 1e-6, &results);
  *log = results.error_log;
  return ok;
}

TEST(StructureFactors, PlaneObservationJacobiansMatchNumerical) {
  std::mt19937 rng(21);
  ceres::EigenQuaternionManifold quaternion;
  PlaneManifold plane_manifold;
  for (int i = 0; i < 20; ++i) {
    const Pose T = randomPose(rng, 1.5, 0.6);
    const Plane landmark = randomPlane(rng);
    // Measured with an error, so that the Jacobians are probed away from the minimum.
    Plane measured = inCamera(landmark, T);
    measured.n = (measured.n + Eigen::Vector3d(0.03, -0.02, 0.01)).normalized();
    measured.d += 0.04;
    const Eigen::Matrix3d A = Eigen::Matrix3d::Random();
    const PlaneObservationFactor cost(measured, A * A.transpose() + Eigen::Matrix3d::Identity());
    PoseBlocks b = blocksOf(T);
    Eigen::Vector4d p = planeBlock(landmark);
    std::string log;
    EXPECT_TRUE(gradientsMatch(cost, {&quaternion, nullptr, &plane_manifold},
                               {b.q.data(), b.t.data(), p.data()}, &log))
        << log;
  }
}

TEST(StructureFactors, DoorFactorJacobiansMatchNumerical) {
  std::mt19937 rng(22);
  ceres::EigenQuaternionManifold quaternion;
  PlaneManifold plane_manifold;
  for (int i = 0; i < 10; ++i) {
    Eigen::Vector4d door = planeBlock(randomPlane(rng));
    Eigen::Vector4d wall = planeBlock(randomPlane(rng));
    std::unique_ptr<ceres::CostFunction> closed(ClosedDoorInWallFactor::create(
        {1.0, 0.5, 1.0}, door.head<3>().dot(wall.head<3>()), 0.0873, 0.1));
    std::string log;
    EXPECT_TRUE(gradientsMatch(*closed, {&plane_manifold, &plane_manifold},
                               {door.data(), wall.data()}, &log))
        << log;
    PoseBlocks anchor = blocksOf(randomPose(rng, 1.0, 0.5));
    std::unique_ptr<ceres::CostFunction> hinge(
        HingeOnWallFactor::create({0.2, 0.9, 2.0}, {0.2, -1.1, 2.0}, 0.03));
    EXPECT_TRUE(gradientsMatch(*hinge, {&quaternion, nullptr, &plane_manifold, &plane_manifold},
                               {anchor.q.data(), anchor.t.data(), door.data(), wall.data()}, &log))
        << log;
  }
}

// A wall at x = 2 facing -x... written n = (1, 0, 0), d = -2; the camera at x = 0.5 sees it
// 1.5 m ahead, d_c = -1.5.
const Plane kWallX2{Eigen::Vector3d::UnitX(), -2.0};

TEST(StructureFactors, PlaneObservationResidualIsTheOffsetAndAngleError) {
  const Pose T_true = poseFromTranslationQuaternion({0.5, 0, 0}, Eigen::Quaterniond::Identity());
  const Plane measured = inCamera(kWallX2, T_true);
  EXPECT_NEAR(measured.d, -1.5, 1e-12);
  const PlaneObservationFactor factor(measured, Eigen::Matrix3d::Identity());
  Eigen::Vector4d wall = planeBlock(kWallX2);

  PoseBlocks at_truth = blocksOf(T_true);
  EXPECT_NEAR(factor.error(at_truth.q.data(), at_truth.t.data(), wall.data()).norm(), 0.0, 1e-12);

  // The pose believed 0.1 m closer to the wall: the wall is predicted 0.1 m nearer (d_c -1.4).
  PoseBlocks closer =
      blocksOf(poseFromTranslationQuaternion({0.6, 0, 0}, Eigen::Quaterniond::Identity()));
  const Eigen::Vector3d e = factor.error(closer.q.data(), closer.t.data(), wall.data());
  EXPECT_NEAR(e(2), +0.1, 1e-12);
  EXPECT_NEAR(e.head<2>().norm(), 0.0, 1e-12);
  // Moving along the wall changes nothing.
  PoseBlocks along =
      blocksOf(poseFromTranslationQuaternion({0.5, 0.7, 0.3}, Eigen::Quaterniond::Identity()));
  EXPECT_NEAR(factor.error(along.q.data(), along.t.data(), wall.data()).norm(), 0.0, 1e-12);

  // Yawed by 10 degrees: the normal's error is sin(10 deg) in the tangent plane, no offset.
  PoseBlocks yawed = blocksOf(poseFromTranslationQuaternion(
      {0.5, 0, 0},
      Eigen::Quaterniond(Eigen::AngleAxisd(degToRad(10.0), Eigen::Vector3d::UnitZ()))));
  const Eigen::Vector3d ey = factor.error(yawed.q.data(), yawed.t.data(), wall.data());
  EXPECT_NEAR(ey.head<2>().norm(), std::sin(degToRad(10.0)), 1e-12);
  EXPECT_NEAR(ey(2), 0.0, 1e-12);

  // Whitened: residual = S e.
  const PlaneObservationFactor weighted(measured, 4.0 * Eigen::Matrix3d::Identity());
  double r[3];
  const double* blocks[] = {closer.q.data(), closer.t.data(), wall.data()};
  ASSERT_TRUE(weighted.Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(r[2], 0.4, 1e-12);
}

TEST(StructureFactors, APlaneSeenFromItsOtherSideIsNoObservation) {
  const Pose T = Pose::Identity();
  const Plane measured = inCamera(kWallX2, T).flipped();
  const PlaneObservationFactor factor(measured, Eigen::Matrix3d::Identity());
  PoseBlocks b = blocksOf(T);
  Eigen::Vector4d wall = planeBlock(kWallX2);
  const double* blocks[] = {b.q.data(), b.t.data(), wall.data()};
  double r[3];
  EXPECT_FALSE(factor.Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(orientedLike(measured, kWallX2, T).n.x(), 1.0, 1e-12);
}

TEST(StructureFactors, AFlippedFitKeepsTheInformationOfItsPoints) {
  // Least squares gives a fit either orientation; turned to agree with its landmark, its
  // information must be what the same points give in the new orientation. An off-centre patch
  // (its tilt and offset correlated) on a wall 3 m ahead.
  const Plane plane{Eigen::Vector3d(0.3, -0.1, -1.0).normalized(), 3.0};
  const Matrix3x2d B = tangentBasis(plane.n);
  const Eigen::Vector3d centre = -plane.d * plane.n + B * Eigen::Vector2d(1.2, -0.4);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const Eigen::Vector3d p = centre + B * Eigen::Vector2d(0.2 * (i - 4.5), 0.1 * (j - 4.5));
      sum += p;
      outer += p * p.transpose();
    }
  }
  const PlaneFitInFrame fit{plane, planeFitInformation(plane, 100, sum, outer, 0.01, 100)};
  const Plane flipped = plane.flipped();
  const Eigen::Matrix3d expected = planeFitInformation(flipped, 100, sum, outer, 0.01, 100);
  ASSERT_GT(std::abs(expected(0, 2)) + std::abs(expected(1, 2)), 1.0);  // correlated
  // A landmark on the other side: the camera at the origin sees it as `flipped`.
  const PlaneFitInFrame turned = orientedLike(fit, flipped, Pose::Identity());
  EXPECT_NEAR(turned.plane.n.dot(flipped.n), 1.0, 1e-12);
  EXPECT_NEAR(turned.plane.d, flipped.d, 1e-12);
  EXPECT_NEAR((turned.information - expected).norm() / expected.norm(), 0.0, 1e-9);
  // Agreeing already: unchanged.
  const PlaneFitInFrame same = orientedLike(fit, plane, Pose::Identity());
  EXPECT_EQ((same.information - fit.information).norm(), 0.0);
}

TEST(StructureFactors, PlaneFitInformationCountsPointsUpToTheCap) {
  // 10 x 10 points on z = 1 in the camera, 0.1 m apart, centred on the optical axis.
  const Plane plane{Eigen::Vector3d::UnitZ(), -1.0};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const Eigen::Vector3d p(0.1 * (i - 4.5), 0.1 * (j - 4.5), 1.0);
      sum += p;
      outer += p * p.transpose();
    }
  }
  const Eigen::Matrix3d info = planeFitInformation(plane, 100, sum, outer, 0.01, 1000);
  EXPECT_NEAR(info(2, 2), 100 / 1e-4, 1e-6);  // the offset: count / sigma^2
  // A centred patch: its offset and its tilt are uncorrelated; each tilt is known from the
  // points' spread, sum of x^2 = 10 * 2 * (0.05^2 + ... + 0.45^2) = 8.25 m^2.
  EXPECT_NEAR((info.topRightCorner<2, 1>().norm()), 0.0, 1e-6);
  EXPECT_NEAR((info.topLeftCorner<2, 2>().trace()), 2 * 8.25 / 1e-4, 1e-6);
  // Capped at 25 points: a quarter of the information.
  const Eigen::Matrix3d capped = planeFitInformation(plane, 100, sum, outer, 0.01, 25);
  EXPECT_NEAR((capped - 0.25 * info).norm(), 0.0, 1e-6);
  const Eigen::Matrix3d S = sqrtInformation3(info);
  EXPECT_NEAR((S.transpose() * S - info).norm() / info.norm(), 0.0, 1e-12);
}

TEST(StructureFactors, APlaneFitMovedToAnotherFrameCostsTheSame) {
  // A mapped keyframe's fit filed on its tracker keyframe: the same plane, and the same cost for
  // a landmark that moved by a little, to first order.
  std::mt19937 rng(24);
  for (int i = 0; i < 10; ++i) {
    const Pose T_world_ref = randomPose(rng, 1.0, 0.4);
    const Pose T_ref_cam = randomPose(rng, 0.3, 0.2);
    const Pose T_world_cam = T_world_ref * T_ref_cam;
    const Plane landmark = randomPlane(rng);
    const Eigen::Matrix3d A = Eigen::Matrix3d::Random();
    const PlaneFitInFrame in_cam{inCamera(landmark, T_world_cam),
                                 A * A.transpose() + 0.1 * Eigen::Matrix3d::Identity()};
    const PlaneFitInFrame in_ref = movePlaneFit(in_cam, T_ref_cam);
    const Plane expected = inCamera(landmark, T_world_ref);
    EXPECT_NEAR(in_ref.plane.n.dot(expected.n), 1.0, 1e-12);
    EXPECT_NEAR(in_ref.plane.d, expected.d, 1e-12);

    Plane moved = landmark;
    moved.n = (moved.n + Eigen::Vector3d(1e-4, -2e-4, 1e-4)).normalized();
    moved.d += 3e-4;
    Eigen::Vector4d block = planeBlock(moved);
    const PlaneObservationFactor at_cam(in_cam.plane, sqrtInformation3(in_cam.information));
    const PlaneObservationFactor at_ref(in_ref.plane, sqrtInformation3(in_ref.information));
    PoseBlocks cam = blocksOf(T_world_cam), ref = blocksOf(T_world_ref);
    double r_cam[3], r_ref[3];
    const double* cam_blocks[] = {cam.q.data(), cam.t.data(), block.data()};
    const double* ref_blocks[] = {ref.q.data(), ref.t.data(), block.data()};
    ASSERT_TRUE(at_cam.Evaluate(cam_blocks, r_cam, nullptr));
    ASSERT_TRUE(at_ref.Evaluate(ref_blocks, r_ref, nullptr));
    const double cost_cam = Eigen::Vector3d(r_cam[0], r_cam[1], r_cam[2]).squaredNorm();
    const double cost_ref = Eigen::Vector3d(r_ref[0], r_ref[1], r_ref[2]).squaredNorm();
    EXPECT_NEAR(cost_ref, cost_cam, 1e-3 * cost_cam + 1e-12) << i;
  }
}

TEST(StructureFactors, ClosedDoorResidualIsEquationOne) {
  const Eigen::Vector3d centre(2.05, 0.0, 1.0);
  Eigen::Vector4d wall = planeBlock(kWallX2);
  // A door 5 cm behind the wall's plane, parallel: only the offset residual, +0.05 / sigma,
  // whichever way its normal points and wherever along the normal its centre is taken.
  const Eigen::Vector3d on_the_wall(2.0, 0.3, 1.0);
  for (const Eigen::Vector3d& at : {centre, on_the_wall}) {
    for (const double orientation : {1.0, -1.0}) {
      const Plane door_plane = Plane{Eigen::Vector3d::UnitX(), -2.05};
      Eigen::Vector4d door = planeBlock(orientation > 0 ? door_plane : door_plane.flipped());
      const ClosedDoorInWallFactor f(at, orientation, 0.1, 0.1);
      double r[4];
      ASSERT_TRUE(f(door.data(), wall.data(), r));
      EXPECT_NEAR(Eigen::Vector3d(r[0], r[1], r[2]).norm(), 0.0, 1e-12);
      EXPECT_NEAR(r[3], 0.05 / 0.1, 1e-12) << "orientation " << orientation;
    }
  }
  // Turned by 4 degrees about the vertical through its centre: the normals differ by
  // 2 sin(2 deg), the offsets agree at the centre.
  const Eigen::Vector3d n =
      Eigen::AngleAxisd(degToRad(4.0), Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d on_wall(2.0, 0.0, 1.0);
  Eigen::Vector4d turned = planeBlock(Plane::fromPointNormal(on_wall, n));
  const ClosedDoorInWallFactor f(on_wall, 1.0, 0.0873, 0.1);
  double r[4];
  ASSERT_TRUE(f(turned.data(), wall.data(), r));
  EXPECT_NEAR(Eigen::Vector3d(r[0], r[1], r[2]).norm(), 2 * std::sin(degToRad(2.0)) / 0.0873, 1e-9);
  EXPECT_NEAR(r[3], 0.0, 1e-12);
}

TEST(StructureFactors, HingeResidualIsTheHingesDistanceToBothPlanes) {
  // A door swung 60 degrees about a hinge at (2, 0.5) on the wall x = 2.
  const Eigen::Vector3d hinge_bottom(2.0, 0.5, 0.0), hinge_top(2.0, 0.5, 2.0);
  const Eigen::Vector3d n_door =
      Eigen::AngleAxisd(degToRad(60.0), Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX();
  Eigen::Vector4d door = planeBlock(Plane::fromPointNormal(hinge_bottom, n_door));
  Eigen::Vector4d wall = planeBlock(kWallX2);
  // The anchor keyframe at the world origin: the hinge in its camera is the world hinge.
  const HingeOnWallFactor f(hinge_bottom, hinge_top, 0.03);
  PoseBlocks anchor = blocksOf(Pose::Identity());
  double r[4];
  ASSERT_TRUE(f(anchor.q.data(), anchor.t.data(), door.data(), wall.data(), r));
  EXPECT_NEAR(Eigen::Vector4d(r[0], r[1], r[2], r[3]).norm(), 0.0, 1e-12);
  // The anchor believed 5 cm further along +x: the hinge is 5 cm past the wall.
  PoseBlocks moved =
      blocksOf(poseFromTranslationQuaternion({0.05, 0, 0}, Eigen::Quaterniond::Identity()));
  ASSERT_TRUE(f(moved.q.data(), moved.t.data(), door.data(), wall.data(), r));
  EXPECT_NEAR(r[0], 0.05 / 0.03, 1e-12);
  EXPECT_NEAR(r[2], 0.05 / 0.03, 1e-12);
  EXPECT_NEAR(r[1], n_door.x() * 0.05 / 0.03, 1e-12);
}

// A box room 4 x 3 m: walls x = +-2, y = +-1.5 and the ground z = 0 (world up +z).
std::vector<Plane> boxRoom() {
  return {Plane{Eigen::Vector3d::UnitX(), -2.0}, Plane{-Eigen::Vector3d::UnitX(), -2.0},
          Plane{Eigen::Vector3d::UnitY(), -1.5}, Plane{-Eigen::Vector3d::UnitY(), -1.5},
          Plane{Eigen::Vector3d::UnitZ(), 0.0}};
}

// Information of a 1 m^2 patch of 100 points 2 m ahead, 1 cm noise.
Eigen::Matrix3d patchInformation(const Plane& in_camera) {
  const Matrix3x2d B = tangentBasis(in_camera.n);
  const Eigen::Vector3d centre = -in_camera.d * in_camera.n;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const Eigen::Vector3d p = centre + B * Eigen::Vector2d(0.1 * (i - 4.5), 0.1 * (j - 4.5));
      sum += p;
      outer += p * p.transpose();
    }
  }
  return planeFitInformation(in_camera, 100, sum, outer, 0.01, 100);
}

TEST(StructureFactors, WallsAndGroundBringDriftedKeyframesBack) {
  std::mt19937 rng(23);
  const std::vector<Plane> room = boxRoom();
  BaProblem problem;
  std::vector<Pose> truth;
  for (int k = 0; k < 5; ++k) {
    const Pose T = poseFromTranslationQuaternion(
        {-1.0 + 0.5 * k, 0.2 * std::sin(k), 1.2},
        Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * k, Eigen::Vector3d::UnitZ())));
    truth.push_back(T);
    // Drifted: up to ~10 cm and ~3 degrees, growing with k; the first holds the gauge.
    problem.poses.push_back(k == 0 ? T : T * randomPose(rng, 0.03 * k, 0.01 * k));
    problem.fixed.push_back(k == 0);
    problem.keyframe_ids.push_back(k);
  }
  for (std::size_t i = 0; i < room.size(); ++i) {
    Plane start = room[i];
    start.d += 0.03;  // the landmarks start 3 cm off too
    problem.planes.push_back(
        {i == 4 ? BaPlaneKind::kGround : BaPlaneKind::kWall, static_cast<int>(i), start, false});
  }
  for (int k = 0; k < 5; ++k) {
    for (std::size_t i = 0; i < room.size(); ++i) {
      const Plane seen = inCamera(room[i], truth[k]);
      problem.plane_observations.push_back({k, static_cast<int>(i), seen, patchInformation(seen)});
    }
  }
  problem.iterations = 50;
  const BaFactorCounts counts = countFactors(problem);
  EXPECT_EQ(counts.wall, 20);
  EXPECT_EQ(counts.ground, 5);
  const BaResult result = solveBundleAdjustment(problem);
  ASSERT_TRUE(result.solved);
  for (int k = 0; k < 5; ++k) {
    const Vector6d err = localCoordinates(truth[k], result.poses[k]);
    EXPECT_LT(err.head<3>().norm(), 1e-4) << "keyframe " << k;
    EXPECT_LT(err.tail<3>().norm(), 1e-5) << "keyframe " << k;
  }
  for (std::size_t i = 0; i < room.size(); ++i) {
    EXPECT_NEAR(result.planes[i].d, room[i].d, 1e-4);
    EXPECT_NEAR(result.planes[i].n.dot(room[i].n), 1.0, 1e-9);
  }
}

TEST(StructureFactors, AClosedDoorIsPulledOntoItsWall) {
  // The wall, fixed, and a door whose own single view put it 6 cm off and 3 degrees turned,
  // weakly; the closed-door factor brings it within a centimetre of its wall.
  BaProblem problem;
  problem.poses = {Pose::Identity()};
  problem.fixed = {1};
  problem.keyframe_ids = {0};
  const Plane door_seen = Plane::fromPointNormal(
      {2.06, 0.0, 1.0},
      Eigen::AngleAxisd(degToRad(3.0), Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX());
  problem.planes = {{BaPlaneKind::kWall, 0, kWallX2, true}, {BaPlaneKind::kDoor, 0, door_seen}};
  problem.plane_observations = {{0, 1, door_seen, 1e-2 * Eigen::Matrix3d::Identity()}};
  BaDoorInWall door;
  door.door = 1;
  door.wall = 0;
  door.closed = true;
  door.centre = {2.06, 0.0, 1.0};
  problem.doors_in_walls = {door};
  problem.iterations = 50;
  EXPECT_EQ(countFactors(problem).closed_door_in_wall, 1);
  const BaResult result = solveBundleAdjustment(problem);
  ASSERT_TRUE(result.solved);
  EXPECT_LT(
      std::abs(result.planes[1].signedDistance(door.centre) - kWallX2.signedDistance(door.centre)),
      0.01);
  EXPECT_GT(result.planes[1].n.dot(kWallX2.n), std::cos(degToRad(0.5)));
}

}  // namespace
}  // namespace lintel::tracking
