#pragma once
// The global optimisation of loop closure (issue 14): a pose graph over every keyframe of a map
// segment. Edges are relative poses: the chain of consecutive keyframes as the tracker and its
// local adjustments left them, and the loops, each an old keyframe and a new one whose relative
// pose a geometric verification measured. Solved with Ceres (Levenberg-Marquardt on a sparse
// Cholesky factorisation) so that a thousand keyframes take well under a second.
#include <vector>

#include "lintel/core/pose.hpp"
#include "lintel/tracking/se3.hpp"

namespace lintel::tracking {

struct PoseGraphEdge {
  int from = 0, to = 0;  ///< slots in PoseGraph::poses
  Pose T_from_to = Pose::Identity();
  Matrix6d information = Matrix6d::Identity();  ///< of localCoordinates (m, rad)
  bool loop = false;  ///< a loop edge (robust loss: pose_graph.cpp)
};

struct PoseGraph {
  std::vector<Pose> poses;  ///< T_world_cam per slot, the start of the solve
  std::vector<char> fixed;  ///< per slot: held (the gauge: the segment's first keyframe)
  std::vector<PoseGraphEdge> edges;
  int iterations = 20;
};

struct PoseGraphResult {
  bool solved = false;
  std::vector<Pose> poses;  ///< per slot (fixed ones unchanged)
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  double solve_ms = 0.0;  ///< wall time (varies between runs; never feeds back)
};

/// Information of a relative pose with independent sigmas: metres on each translation axis,
/// radians on each rotation axis.
Matrix6d relativePoseInformation(double translation_sigma, double rotation_sigma);

/// Solves the graph on one thread (the result does not depend on the machine).
PoseGraphResult solvePoseGraph(const PoseGraph& graph);

}  // namespace lintel::tracking
