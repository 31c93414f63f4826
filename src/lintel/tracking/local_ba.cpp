#include "lintel/tracking/local_ba.hpp"

#include <array>
#include <chrono>
#include <memory>

#include <ceres/ceres.h>

#include "lintel/tracking/ceres_setup.hpp"
#include "lintel/tracking/factors.hpp"
#include "lintel/tracking/structure_factors.hpp"

namespace lintel::tracking {

namespace {

constexpr double kChi2ThreeDof = 7.815;  // 95 % gate of reprojection (2) + depth (1)

// The structural factors of the problem on its pose and plane blocks (structure_factors.hpp).
void addStructureFactors(const BaProblem& in, std::vector<PoseBlocks>& poses,
                         std::vector<Eigen::Vector4d>& planes, ceres::LossFunction* loss,
                         ceres::Problem& problem) {
  for (const BaPlaneObservation& o : in.plane_observations) {
    auto* cost = new PlaneObservationFactor(o.in_camera, sqrtInformation3(o.information));
    problem.AddResidualBlock(cost, loss, poses[o.keyframe].q.data(), poses[o.keyframe].t.data(),
                             planes[o.plane].data());
  }
  const BaStructureSigmas& sigma = in.structure_sigmas;
  for (const BaDoorInWall& c : in.doors_in_walls) {
    double* door = planes[c.door].data();
    double* wall = planes[c.wall].data();
    if (c.closed) {
      const double orientation = planes[c.door].head<3>().dot(planes[c.wall].head<3>());
      problem.AddResidualBlock(ClosedDoorInWallFactor::create(c.centre, orientation,
                                                              sigma.door_angle, sigma.door_offset),
                               loss, door, wall);
    } else if (c.anchor >= 0) {
      problem.AddResidualBlock(HingeOnWallFactor::create(c.hinge_bottom, c.hinge_top, sigma.hinge),
                               loss, poses[c.anchor].q.data(), poses[c.anchor].t.data(), door,
                               wall);
    }
  }
}

}  // namespace

BaFactorCounts countFactors(const BaProblem& in) {
  BaFactorCounts n;
  n.reprojection = static_cast<int>(in.observations.size());
  n.odometry = static_cast<int>(in.odometry.size());
  for (const BaPlaneObservation& o : in.plane_observations) {
    const BaPlaneKind kind = in.planes[o.plane].kind;
    ++(kind == BaPlaneKind::kWall ? n.wall : kind == BaPlaneKind::kGround ? n.ground : n.door);
  }
  for (const BaDoorInWall& c : in.doors_in_walls) {
    if (c.closed)
      ++n.closed_door_in_wall;
    else if (c.anchor >= 0)
      ++n.hinge_on_wall;
  }
  return n;
}

BaResult solveBundleAdjustment(const BaProblem& in) {
  const auto start = std::chrono::steady_clock::now();
  BaResult out;
  out.poses = in.poses;
  out.points = in.points;
  for (const BaPlane& p : in.planes) out.planes.push_back(p.plane);
  const bool has_factors =
      !in.observations.empty() || !in.plane_observations.empty() || !in.odometry.empty();
  if (!has_factors || in.iterations <= 0) return out;

  std::vector<PoseBlocks> poses;
  poses.reserve(in.poses.size());
  for (const Pose& T : in.poses) poses.push_back(toBlocks(T));
  std::vector<std::array<double, 3>> points;
  points.reserve(in.points.size());
  for (const auto& p : in.points) points.push_back({p.x(), p.y(), p.z()});
  std::vector<Eigen::Vector4d> planes;
  planes.reserve(in.planes.size());
  for (const BaPlane& p : in.planes) planes.push_back(planeBlock(p.plane));

  ceres::Problem problem(nonOwningProblemOptions());
  ceres::EigenQuaternionManifold quaternion_manifold;
  ceres::HuberLoss huber(std::sqrt(kChi2ThreeDof));
  PlaneManifold plane_manifold;

  for (const BaObservation& o : in.observations) {
    auto* cost = new ceres::AutoDiffCostFunction<ReprojectionDepthFactor, 3, 4, 3, 3>(
        new ReprojectionDepthFactor(in.camera, o.uv, o.sigma_px, o.depth, o.depth_sigma));
    problem.AddResidualBlock(cost, &huber, poses[o.keyframe].q.data(), poses[o.keyframe].t.data(),
                             points[o.point].data());
  }
  for (const BaOdometry& e : in.odometry) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseFactor, 6, 4, 3, 4, 3>(
        new RelativePoseFactor(e.T_from_to, sqrtInformation(e.information)));
    problem.AddResidualBlock(cost, nullptr, poses[e.from].q.data(), poses[e.from].t.data(),
                             poses[e.to].q.data(), poses[e.to].t.data());
  }
  addStructureFactors(in, poses, planes, &huber, problem);
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (!problem.HasParameterBlock(planes[i].data())) continue;
    problem.SetManifold(planes[i].data(), &plane_manifold);
    if (in.planes[i].fixed) problem.SetParameterBlockConstant(planes[i].data());
  }
  setUpPoseBlocks(problem, poses, in.fixed, &quaternion_manifold);

  const ceres::Solver::Options options = quietSolverOptions(ceres::DENSE_SCHUR, in.iterations);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  recordSolve(summary, start, out);
  if (!out.solved) return out;
  for (std::size_t k = 0; k < poses.size(); ++k) out.poses[k] = fromBlocks(poses[k]);
  for (std::size_t i = 0; i < points.size(); ++i)
    out.points[i] = {points[i][0], points[i][1], points[i][2]};
  for (std::size_t i = 0; i < planes.size(); ++i) out.planes[i] = planeOfBlock(planes[i].data());
  for (std::size_t i = 0; i < in.observations.size(); ++i) {
    const BaObservation& o = in.observations[i];
    const ReprojectionDepthFactor f(in.camera, o.uv, o.sigma_px, o.depth, o.depth_sigma);
    double r[3];
    const bool ok =
        f(poses[o.keyframe].q.data(), poses[o.keyframe].t.data(), points[o.point].data(), r);
    if (!ok || r[0] * r[0] + r[1] * r[1] + r[2] * r[2] > kChi2ThreeDof)
      out.outliers.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace lintel::tracking
