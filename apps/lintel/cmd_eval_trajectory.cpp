// lintel eval-trajectory EST.txt GT.txt [--max-dt S] [--json]: an estimated TUM trajectory
// against a reference one, ATE after a rigid alignment and RPE over 1 s as the TUM benchmark's
// tools compute them (docs/evaluation.md).
#include <cstdio>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "lintel/core/error.hpp"
#include "trajectory_table.hpp"

namespace lintel::cli {

void printTrajectoryTable(const eval::TrajectoryMetrics& m,
                          const eval::TrajectoryOptions& options) {
  std::printf("%-10s %9s %9s %9s %9s\n", "", "rmse", "mean", "median", "max");
  std::printf("%-10s %9.4f %9.4f %9.4f %9.4f\n", "ATE m", m.ate_rmse, m.ate_mean, m.ate_median,
              m.ate_max);
  std::printf("RPE over %g s: translation rmse %.4f m, rotation rmse %.3f deg (%zu pose pairs)\n",
              options.rpe_delta, m.rpe_trans_rmse, m.rpe_rot_rmse_deg, m.rpe_pairs);
  std::printf("poses: %zu estimated, %zu reference, %zu associated within %g s\n",
              m.estimated_poses, m.reference_poses, m.associated_poses,
              options.max_time_difference);
}

void addEvalTrajectoryCommand(CLI::App& app) {
  struct Args {
    std::string estimated, reference;
    eval::TrajectoryOptions options;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "eval-trajectory", "ATE and RPE of an estimated TUM trajectory against a reference one");
  cmd->add_option("EST", args->estimated, "Estimated trajectory (TUM: t tx ty tz qx qy qz qw)")
      ->required();
  cmd->add_option("GT", args->reference, "Reference trajectory (TUM)")->required();
  cmd->add_option("--max-dt", args->options.max_time_difference,
                  "s; poses associate when their timestamps differ by less")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the figures as JSON");
  cmd->callback([args] {
    if (!(args->options.max_time_difference > 0.0)) {
      throw ConfigError("--max-dt must be positive, got " +
                        std::to_string(args->options.max_time_difference));
    }
    const eval::TrajectoryMetrics m =
        eval::evaluateTrajectoryFiles(args->estimated, args->reference, args->options);
    if (args->json) {
      nlohmann::json j = eval::trajectoryToJson(m);
      j["estimated"] = args->estimated;
      j["reference"] = args->reference;
      j["max_time_difference_s"] = args->options.max_time_difference;
      j["rpe_delta_s"] = args->options.rpe_delta;
      std::printf("%s\n", j.dump(2).c_str());
      return;
    }
    std::printf("trajectory: %s against %s\n", args->estimated.c_str(), args->reference.c_str());
    printTrajectoryTable(m, args->options);
  });
}

}  // namespace lintel::cli
