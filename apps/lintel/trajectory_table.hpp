#pragma once
// The trajectory figures as `lintel eval-trajectory` and `lintel eval` print them.
#include "lintel/eval/trajectory_metrics.hpp"

namespace lintel::cli {

/// Prints ATE (rmse, mean, median, max), RPE and the pose counts as a small table on stdout.
void printTrajectoryTable(const eval::TrajectoryMetrics& m, const eval::TrajectoryOptions& options);

}  // namespace lintel::cli
