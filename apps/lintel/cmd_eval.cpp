// lintel eval SCENE_GRAPH.json GROUND_TRUTH.json [--out metrics.json]: how well a map matches
// the truth (walls, doors, passages, rooms and the room graph, and the map's trajectory when
// trajectory.txt and groundtruth.txt lie beside the two files), as a table and as JSON
// (docs/evaluation.md).
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "lintel/eval/passage_metrics.hpp"
#include "lintel/eval/route_metrics.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/eval/topology_metrics.hpp"
#include "lintel/eval/trajectory_metrics.hpp"
#include "lintel/io/json_io.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/sim/ground_truth_json.hpp"
#include "trajectory_table.hpp"

namespace lintel::cli {

namespace {
std::string metric(double value) { return metricText(value, 3); }
}  // namespace

void addEvalCommand(CLI::App& app) {
  struct Args {
    std::string scene_graph, ground_truth, out;
    eval::EvalOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("eval", "Score a scene graph against simulator ground truth");
  cmd->add_option("SCENE_GRAPH", args->scene_graph, "scene_graph.json from lintel map")->required();
  cmd->add_option("GROUND_TRUTH", args->ground_truth, "ground_truth.json from lintel simulate")
      ->required();
  cmd->add_option("--out", args->out, "Write the metrics as JSON");
  cmd->add_option("--min-observed-frames", args->options.min_observed_frames,
                  "Ground-truth elements seen in fewer frames do not count in recall")
      ->capture_default_str();
  cmd->callback([args] {
    const SceneGraph graph = io::readSceneGraph(args->scene_graph);
    const sim::GroundTruth truth = sim::readGroundTruth(args->ground_truth);
    const eval::StructureMetrics m = eval::evaluateStructure(graph, truth, args->options);
    const eval::PassageMetrics pm = eval::evaluatePassages(graph, truth, args->options);
    const eval::TopologyMetrics tm = eval::evaluateTopology(graph, truth, args->options);
    const eval::RouteScore routes =
        eval::evaluateRoutes(graph, truth, tm.room_matches, args->options);
    const eval::TrajectoryOptions trajectory_options;
    const eval::MapTrajectoryMetrics trajectory =
        eval::evaluateMapTrajectory(args->scene_graph, args->ground_truth, trajectory_options);
    std::printf("%-8s %9s %9s %9s %5s %5s %5s\n", "", "precision", "recall", "f1", "tp", "fp",
                "fn");
    auto row = [](const char* name, const eval::DetectionScore& s) {
      std::printf("%-8s %9s %9s %9s %5d %5d %5d\n", name, metric(s.precision()).c_str(),
                  metric(s.recall()).c_str(), metric(s.f1()).c_str(), s.true_positives,
                  s.false_positives, s.false_negatives);
    };
    row("walls", m.walls);
    row("doors", m.doors);
    row("windows", m.windows);
    row("passages", pm.passages);
    row("rooms", tm.rooms);
    std::printf(
        "doors: state accuracy %s, median errors: centroid %s m, width %s m, height %s m "
        "(open doors: width %s m, height %s m)\n",
        metric(m.doors.state_accuracy).c_str(), metric(m.doors.centroid_error_median).c_str(),
        metric(m.doors.width_error_median).c_str(), metric(m.doors.height_error_median).c_str(),
        metric(m.doors.open_width_error_median).c_str(),
        metric(m.doors.open_height_error_median).c_str());
    const eval::PassageScore& p = pm.passages;
    std::printf(
        "passages: recall traversed %s (%d/%d), observed untraversed %s (%d/%d), "
        "traversable accuracy %s, kind accuracy %s (of %d with a kind)\n",
        metric(p.recallTraversed()).c_str(), p.found_crossed, p.gt_crossed,
        metric(p.recallObservedUntraversed()).c_str(), p.found_uncrossed, p.gt_uncrossed,
        metric(p.traversable_accuracy).c_str(), metric(p.kind_accuracy).c_str(), p.kind_known);
    std::printf(
        "passages: median errors: centroid %s m, width %s m (openings %s m), height %s m; "
        "through open doors: width %s m, height %s m; matched with traversals %d, as openings "
        "%d\n",
        metric(p.centroid_error_median).c_str(), metric(p.width_error_median).c_str(),
        metric(p.width_error_median_opening).c_str(), metric(p.height_error_median).c_str(),
        metric(p.open_door_width_error_median).c_str(),
        metric(p.open_door_height_error_median).c_str(), p.matched_with_traversals,
        p.matched_with_opening);
    std::printf(
        "distractors: %d observed, %d with a false passage (rate %s), %d with a false door (rate "
        "%s)\n",
        pm.distractors.count, pm.distractors.false_passages,
        metric(pm.distractors.falsePassageRate()).c_str(), pm.distractors.false_doors,
        metric(pm.distractors.falseDoorRate()).c_str());
    std::printf("rooms: median IoU %s over %d matched\n", metric(tm.rooms.iou_median).c_str(),
                tm.rooms.true_positives);
    const eval::ConnectivityScore& c = tm.connectivity;
    std::printf(
        "connectivity: edges precision %s, recall %s, f1 %s (tp %d, fp %d, fn %d), exact %s, "
        "traversable accuracy %s\n",
        metric(c.precision()).c_str(), metric(c.recall()).c_str(), metric(c.f1()).c_str(),
        c.true_positives, c.false_positives, c.false_negatives, c.exact ? "yes" : "no",
        metric(c.traversable_accuracy).c_str());
    std::printf(
        "routes: %d of %d connected room pairs found, %d within 20 %% of the truth's length "
        "(median ratio %s, worst error %s)\n",
        routes.found, routes.pairs, routes.within_tolerance,
        metric(routes.length_ratio_median).c_str(), metric(routes.length_ratio_max_error).c_str());
    if (trajectory.evaluated()) {
      std::printf("trajectory: %s against %s, %ld frames lost\n", trajectory.estimated.c_str(),
                  trajectory.reference.c_str(), trajectory.frames_lost);
      printTrajectoryTable(trajectory.metrics, trajectory_options);
    } else {
      std::printf("trajectory: not evaluated (%s)\n", trajectory.omitted.c_str());
    }
    if (!args->out.empty()) {
      nlohmann::json j = eval::metricsToJson(m, pm, tm);
      j["routes"] = eval::routesToJson(routes);
      if (trajectory.evaluated()) {
        j["trajectory"] = eval::trajectoryToJson(trajectory.metrics);
        j["trajectory"]["frames_lost"] = trajectory.frames_lost;
      }
      io::writeJson(args->out, j);
    }
  });
}

}  // namespace lintel::cli
