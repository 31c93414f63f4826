#pragma once
// What the back end's two Ceres problems (the local bundle adjustment and the loop closure's pose
// graph) set up the same way: pose blocks on the quaternion manifold, some held fixed, and a
// silent single-threaded solve whose result does not depend on the machine, and what the solve
// reports.
#include <chrono>
#include <vector>

#include <ceres/ceres.h>

#include "lintel/tracking/factors.hpp"

namespace lintel::tracking {

/// A problem that owns neither its manifolds nor its losses (they live on the caller's stack).
inline ceres::Problem::Options nonOwningProblemOptions() {
  ceres::Problem::Options options;
  options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

/// Puts each pose block that the problem uses on `quaternion`, and holds those marked fixed.
inline void setUpPoseBlocks(ceres::Problem& problem, std::vector<PoseBlocks>& poses,
                            const std::vector<char>& fixed, ceres::Manifold* quaternion) {
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (!problem.HasParameterBlock(poses[k].q.data())) continue;
    problem.SetManifold(poses[k].q.data(), quaternion);
    if (fixed[k]) {
      problem.SetParameterBlockConstant(poses[k].q.data());
      problem.SetParameterBlockConstant(poses[k].t.data());
    }
  }
}

/// Levenberg-Marquardt with `solver`, at most `iterations`, one thread, no output.
inline ceres::Solver::Options quietSolverOptions(ceres::LinearSolverType solver, int iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = solver;
  options.max_num_iterations = iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

/// Fills a solver result's solved, initial_cost, final_cost, iterations and solve_ms (wall time
/// since `start`) from the summary (BaResult, PoseGraphResult).
template <typename Result>
void recordSolve(const ceres::Solver::Summary& summary,
                 std::chrono::steady_clock::time_point start, Result& out) {
  out.solved = summary.IsSolutionUsable();
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size());
  out.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace lintel::tracking
