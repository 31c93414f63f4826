// lintel demo: the whole system on data it makes itself, so a new user sees it work at once:
// simulate the default office, read it back, and run every stage that exists on it.
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/eval/trajectory_metrics.hpp"
#include "lintel/pipeline/config.hpp"
#include "lintel/io/dataset_info.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/simulate.hpp"
#include "progress.hpp"

namespace lintel::cli {

void addDemoCommand(CLI::App& app) {
  struct Args {
    std::string out = "lintel_demo";
    double duration = 20.0;
    bool quiet = false;
    bool true_poses = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("demo", "Simulate the default office and run the pipeline on it");
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--duration", args->duration, "Seconds of walk (0 = the whole tour)")->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "No progress output");
  cmd->add_flag("--true-poses", args->true_poses,
                "Map at the simulator's true poses instead of tracking the camera with Lintel's tracker");
  cmd->callback([args] {
    pipeline::Config config;
    config.walk.duration = args->duration;
    const sim::FloorPlan plan = sim::makePreset("office", 1);
    std::printf("demo: 1/4 simulating %s into %s\n", plan.name.c_str(), args->out.c_str());
    const auto r = runSimulate(plan, config, 1, args->out, args->quiet, {"ground_truth.json"});
    std::printf("demo:     %zu frames, %zu walls, %zu doors, %zu passages, %zu rooms in the ground truth\n",
                r.frames, r.ground_truth.walls.size(), r.ground_truth.doors.size(),
                r.ground_truth.passages.size(), r.ground_truth.rooms.size());
    std::printf("demo: 2/4 reading it back\n");
    const auto seq = io::openDataset(args->out, config.dataset);
    const auto s = io::summarizeDataset(*seq, 30);
    std::printf("demo:     read back %zu frames (%s, %d x %d), %.1f %% valid depth, median %.2f m, "
                "labels %s, poses %zu\n",
                s.frames, s.format.c_str(), s.intrinsics.width, s.intrinsics.height,
                100.0 * s.valid_fraction, s.depth_median, s.labels ? "yes" : "no", s.posed_frames);
    std::printf("demo: 3/4 %s, mapping walls, grounds and doors into %s/map\n",
                args->true_poses ? "at the true poses" : "tracking the camera", args->out.c_str());
    DatasetArgs dataset;
    dataset.path = args->out;
    const SceneGraph graph = runMap(dataset, args->out + "/map", config, "", args->quiet, false, false, false,
                                    /*track=*/!args->true_poses);
    std::printf("demo: 4/4 scoring the map against the ground truth\n");
    const auto m = eval::evaluateStructure(graph, r.ground_truth);
    std::printf("demo:     walls precision %.2f recall %.2f; doors precision %.2f recall %.2f, state accuracy %.2f\n",
                m.walls.precision(), m.walls.recall(), m.doors.precision(), m.doors.recall(), m.doors.state_accuracy);
    if (!args->true_poses) {
      const auto t = eval::evaluateTrajectoryFiles(args->out + "/map/trajectory.txt", args->out + "/groundtruth.txt");
      std::printf("demo:     tracked trajectory against the truth: ATE %.3f m, RPE over 1 s %.3f m / %.2f deg\n",
                  t.ate_rmse, t.rpe_trans_rmse, t.rpe_rot_rmse_deg);
    }
  });
}

}  // namespace lintel::cli
