#include "lintel/tracking/pose_graph.hpp"

#include <chrono>

#include <ceres/ceres.h>

#include "lintel/tracking/ceres_setup.hpp"
#include "lintel/tracking/factors.hpp"

namespace lintel::tracking {

namespace {

// A loop edge whose whitened error exceeds this many sigmas counts linearly, which limits the
// pull of a loop that disagrees with the others. It cannot stop a lone wrong loop from bending
// the chain (a long chain yields to any steady pull): the verification keeps those out.
constexpr double kLoopLossScale = 3.0;

}  // namespace

Matrix6d relativePoseInformation(double translation_sigma, double rotation_sigma) {
  Vector6d d;
  d.head<3>().setConstant(1.0 / (translation_sigma * translation_sigma));
  d.tail<3>().setConstant(1.0 / (rotation_sigma * rotation_sigma));
  return d.asDiagonal();
}

PoseGraphResult solvePoseGraph(const PoseGraph& graph) {
  const auto start = std::chrono::steady_clock::now();
  PoseGraphResult out;
  out.poses = graph.poses;
  if (graph.edges.empty() || graph.iterations <= 0) return out;

  std::vector<PoseBlocks> poses;
  poses.reserve(graph.poses.size());
  for (const Pose& T : graph.poses) poses.push_back(toBlocks(T));

  ceres::Problem problem(nonOwningProblemOptions());
  ceres::EigenQuaternionManifold quaternion_manifold;
  ceres::HuberLoss loop_loss(kLoopLossScale);
  for (const PoseGraphEdge& e : graph.edges) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseFactor, 6, 4, 3, 4, 3>(
        new RelativePoseFactor(e.T_from_to, sqrtInformation(e.information)));
    problem.AddResidualBlock(cost, e.loop ? &loop_loss : nullptr, poses[e.from].q.data(),
                             poses[e.from].t.data(), poses[e.to].q.data(), poses[e.to].t.data());
  }
  setUpPoseBlocks(problem, poses, graph.fixed, &quaternion_manifold);

  // A chain with a few loops: very sparse normal equations.
  ceres::Solver::Options options =
      quietSolverOptions(ceres::SPARSE_NORMAL_CHOLESKY, graph.iterations);
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  recordSolve(summary, start, out);
  if (!out.solved) return out;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (!graph.fixed[k]) out.poses[k] = orthonormalised(fromBlocks(poses[k]));
  }
  return out;
}

}  // namespace lintel::tracking
