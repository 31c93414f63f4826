// lintel eval SCENE_GRAPH.json GROUND_TRUTH.json [--out metrics.json]: how well a map matches
// the truth (walls, doors, passages, rooms and the room graph, and the map's trajectory when
// trajectory.txt and groundtruth.txt lie beside the two files), as a table and as JSON
// (docs/evaluation.md).
#include <cstdio>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "lintel/eval/passage_metrics.hpp"
#include "lintel/eval/route_metrics.hpp"
#include "lintel/eval/structure_metrics.hpp"
#include "lintel/eval/topology_metrics.hpp"
#include "lintel/eval/trajectory_metrics.hpp"
#include "lintel/io/ground_truth_json.hpp"
#include "lintel/io/json_io.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "trajectory_table.hpp"

namespace lintel::cli {

void addEvalCommand(CLI::App& app) {
  struct Args {
    std::string scene_graph, ground_truth, out;
    eval::EvalOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("eval", "Score a scene graph against simulator ground truth");
  cmd->add_option("SCENE_GRAPH", args->scene_graph, "scene_graph.json from lintel map")->required();
  cmd->add_option("GROUND_TRUTH", args->ground_truth, "ground_truth.json from lintel simulate")->required();
  cmd->add_option("--out", args->out, "Write the metrics as JSON");
  cmd->add_option("--min-observed-frames", args->options.min_observed_frames,
                  "Ground-truth elements seen in fewer frames do not count in recall")->capture_default_str();
  cmd->callback([args] {
    const SceneGraph graph = io::readSceneGraph(args->scene_graph);
    const sim::GroundTruth truth = io::readGroundTruth(args->ground_truth);
    const eval::StructureMetrics m = eval::evaluateStructure(graph, truth, args->options);
    const eval::PassageMetrics pm = eval::evaluatePassages(graph, truth, args->options);
    const eval::TopologyMetrics tm = eval::evaluateTopology(graph, truth, args->options);
    const eval::RouteScore routes = eval::evaluateRoutes(graph, truth, tm.room_matches, args->options);
    const eval::TrajectoryOptions trajectory_options;
    const eval::MapTrajectoryMetrics trajectory =
        eval::evaluateMapTrajectory(args->scene_graph, args->ground_truth, trajectory_options);
    std::printf("%-8s %9s %9s %9s %5s %5s %5s\n", "", "precision", "recall", "f1", "tp", "fp", "fn");
    auto row = [](const char* name, const eval::DetectionScore& s) {
      std::printf("%-8s %9.3f %9.3f %9.3f %5d %5d %5d\n", name, s.precision(), s.recall(), s.f1(), s.true_positives,
                  s.false_positives, s.false_negatives);
    };
    row("walls", m.walls);
    row("doors", m.doors);
    row("passages", pm.passages);
    row("rooms", tm.rooms);
    std::printf("doors: state accuracy %.3f, median errors: centroid %.3f m, width %.3f m, height %.3f m\n",
                m.doors.state_accuracy, m.doors.centroid_error_median, m.doors.width_error_median,
                m.doors.height_error_median);
    const eval::PassageScore& p = pm.passages;
    std::printf("passages: recall traversed %.3f (%d/%d), observed untraversed %.3f (%d/%d), traversable accuracy %.3f, "
                "kind accuracy %.3f (of %d with a kind)\n",
                p.recallTraversed(), p.found_crossed, p.gt_crossed, p.recallObservedUntraversed(), p.found_uncrossed,
                p.gt_uncrossed, p.traversable_accuracy, p.kind_accuracy, p.kind_known);
    std::printf("passages: median errors: centroid %.3f m, width %.3f m (openings %.3f m); matched with traversals %d, "
                "as openings %d\n",
                p.centroid_error_median, p.width_error_median, p.width_error_median_opening, p.matched_with_traversals,
                p.matched_with_opening);
    std::printf("distractors: %d observed, %d with a false passage (rate %.3f)\n", pm.distractors.count,
                pm.distractors.false_passages, pm.distractors.falsePassageRate());
    std::printf("rooms: median IoU %.3f over %d matched\n", tm.rooms.iou_median, tm.rooms.true_positives);
    const eval::ConnectivityScore& c = tm.connectivity;
    std::printf("connectivity: edges precision %.3f, recall %.3f, f1 %.3f (tp %d, fp %d, fn %d), exact %s, "
                "traversable accuracy %.3f\n",
                c.precision(), c.recall(), c.f1(), c.true_positives, c.false_positives, c.false_negatives,
                c.exact ? "yes" : "no", c.traversable_accuracy);
    std::printf("routes: %d of %d connected room pairs found, %d within 20 %% of the truth's length (median ratio %.3f, "
                "worst error %.3f)\n",
                routes.found, routes.pairs, routes.within_tolerance, routes.length_ratio_median, routes.length_ratio_max_error);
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
