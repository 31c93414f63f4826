// lintel demo: the whole system on data it makes itself, so a new user sees it work at once:
// simulate the default office on a tour through every room, read it back, run every stage that
// exists on it, score it, and say which files to open.
#include <chrono>
#include <cstdio>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "lintel/eval/passage_metrics.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/eval/topology_metrics.hpp"
#include "lintel/eval/trajectory_metrics.hpp"
#include "lintel/io/dataset_info.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/segmenter_yaml.hpp"
#include "lintel/perception/segmenter.hpp"
#include "lintel/pipeline/config.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/simulate.hpp"
#include "progress.hpp"

namespace lintel::cli {

namespace {
std::string metric(double value) { return metricText(value, 2); }
}  // namespace

void addDemoCommand(CLI::App& app) {
  struct Args {
    std::string out = "lintel_demo";
    double duration = 0.0;  // the whole tour: every room the office has a way into
    bool quiet = false;
    bool true_poses = false;
    std::string segmenter;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("demo", "Simulate the default office and run the pipeline on it");
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--duration", args->duration,
                  "Seconds of walk (0 = the whole tour, through every room)")
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "No progress output");
  cmd->add_flag(
      "--true-poses", args->true_poses,
      "Map at the simulator's true poses instead of tracking the camera with Lintel's tracker");
  addSegmenterOption(*cmd, args->segmenter);
  cmd->callback([args] {
    const auto start = std::chrono::steady_clock::now();
    // A bad segmenter file fails now, not after minutes of simulation.
    if (!args->segmenter.empty())
      perception::Segmenter check(io::readSegmenterYaml(args->segmenter));
    pipeline::Config config;
    config.walk.duration = args->duration;
    const sim::FloorPlan plan = sim::makePreset("office", 1);
    std::printf("demo: 1/4 simulating %s into %s\n", plan.name.c_str(), args->out.c_str());
    const auto r = runSimulate(plan, config, 1, args->out, args->quiet, {"ground_truth.json"});
    std::printf(
        "demo:     %zu frames, %zu walls, %zu doors, %zu passages, %zu rooms in the ground truth\n",
        r.frames, r.ground_truth.walls.size(), r.ground_truth.doors.size(),
        r.ground_truth.passages.size(), r.ground_truth.rooms.size());
    std::printf("demo: 2/4 reading it back\n");
    const auto seq = io::openDataset(args->out, config.dataset);
    const auto s = io::summarizeDataset(*seq, 30);
    std::printf(
        "demo:     read back %zu frames (%s, %d x %d), %.1f %% valid depth, median %.2f m, "
        "labels %s, poses %zu\n",
        s.frames, s.format.c_str(), s.intrinsics.width, s.intrinsics.height,
        100.0 * s.valid_fraction, s.depth_median, s.labels ? "yes" : "no", s.posed_frames);
    std::printf(
        "demo: 3/4 %s, mapping walls, grounds, doors, passages, windows and rooms into %s/map\n",
        args->true_poses ? "at the true poses" : "tracking the camera", args->out.c_str());
    DatasetArgs dataset;
    dataset.path = args->out;
    MapRunArgs run;
    run.quiet = args->quiet;
    run.track = !args->true_poses;
    run.segmenter = args->segmenter;
    const SceneGraph graph = runMap(dataset, args->out + "/map", config, run);
    std::printf("demo: 4/4 scoring the map against the ground truth\n");
    const auto m = eval::evaluateStructure(graph, r.ground_truth);
    const auto p = eval::evaluatePassages(graph, r.ground_truth);
    const auto t = eval::evaluateTopology(graph, r.ground_truth);
    auto pr = [](const eval::DetectionScore& s) {
      return metric(s.precision()) + " / " + metric(s.recall());
    };
    std::printf(
        "demo:     precision / recall: walls %s, doors %s (state accuracy %s), windows %s, "
        "passages %s, "
        "rooms %s\n",
        pr(m.walls).c_str(), pr(m.doors).c_str(), metric(m.doors.state_accuracy).c_str(),
        pr(m.windows).c_str(), pr(p.passages).c_str(), pr(t.rooms).c_str());
    if (!args->true_poses) {
      const auto tr = eval::evaluateTrajectoryFiles(args->out + "/map/trajectory.txt",
                                                    args->out + "/groundtruth.txt");
      std::printf(
          "demo:     tracked trajectory against the truth: ATE %.3f m, RPE over 1 s %.3f m / %.2f "
          "deg\n",
          tr.ate_rmse, tr.rpe_trans_rmse, tr.rpe_rot_rmse_deg);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string map = args->out + "/map";
    std::printf(
        "demo: done in %.0f s. Open %s/floorplan.svg in a web browser: the floor plan seen from "
        "above "
        "(rooms, walls, doors, passages, windows, the camera's path; hover for details)\n",
        seconds, map.c_str());
    std::printf(
        "demo:     also in %s: scene_graph.json (the graph, docs/scene_graph.md), scene_graph.dot "
        "(Graphviz), walls.ply (the walls' points), trajectory.txt, report.json\n",
        map.c_str());
    std::printf(
        "demo:     the simulated sequence is in %s (rgb/, depth/, semantic/, ground_truth.json)\n",
        args->out.c_str());
    if (graph.rooms.size() >= 2) {
      std::printf(
          "demo:     next: lintel route %s/scene_graph.json --from %s --to %s --svg route.svg\n",
          map.c_str(), graph.rooms.front().id.c_str(), graph.rooms.back().id.c_str());
    }
  });
}

}  // namespace lintel::cli
