// lintel map DATASET --out DIR: posed RGB-D frames in; walls, grounds, doors, passages, windows
// and rooms out, as a scene graph with its point support, a Graphviz and a floor-plan picture,
// the trajectory and a report.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/floorplan_svg.hpp"
#include "lintel/io/frame_stream.hpp"
#include "lintel/io/json_io.hpp"
#include "lintel/io/ply.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/io/trajectory.hpp"
#include "lintel/pipeline/structural_pipeline.hpp"
#include "progress.hpp"

namespace lintel::cli {

namespace {

struct MapArgs {
  CommonArgs common;
  DatasetArgs dataset;
  std::string out;
  std::string poses;
  bool ablation = false;
};

// The pose of every frame: from --poses (nearest timestamp within the association gap) or from
// the dataset. A frame without one is an error naming the first uncovered timestamp.
std::vector<Pose> framePoses(const io::FileSequence& seq, const std::string& poses_file, double max_dt) {
  std::vector<Pose> poses;
  const auto& frames = seq.index().frames;
  if (!poses_file.empty()) return io::posesForFrames(poses_file, frames, max_dt);
  for (const auto& f : frames) {
    if (!f.T_world_cam) {
      throw DataError(seq.index().root.string() + ": frame " + f.name +
                      " has no pose; pass --poses FILE (a TUM trajectory from any SLAM system)");
    }
    poses.push_back(*f.T_world_cam);
  }
  return poses;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

// Support cells of every entity as coloured points, one colour per entity.
io::PointCloud supportCloud(const mapping::StructuralMap& map) {
  io::PointCloud cloud;
  auto colour = [](int id, int layer) {
    const unsigned h = static_cast<unsigned>(id * 2654435761u + static_cast<unsigned>(layer) * 97u);
    return std::array<std::uint8_t, 3>{static_cast<std::uint8_t>(60 + h % 180), static_cast<std::uint8_t>(60 + (h >> 8) % 180),
                                       static_cast<std::uint8_t>(60 + (h >> 16) % 180)};
  };
  auto addVertical = [&](const mapping::VerticalEntity& e, SemanticClass cls) {
    e.grid.forEachCell([&](double u, double v, std::uint32_t) {
      cloud.points.push_back(e.at(u, v).cast<float>());
      cloud.colors.push_back(colour(e.id, static_cast<int>(cls)));
      cloud.labels.push_back(static_cast<std::uint16_t>(cls));
    });
  };
  for (const auto& w : map.walls()) addVertical(w, SemanticClass::kWall);
  for (const auto* d : map.reportedDoors()) addVertical(*d, SemanticClass::kDoor);
  for (const auto& g : map.grounds()) {
    g.grid.forEachCell([&](double u, double v, std::uint32_t) {
      cloud.points.push_back(g.at(u, v).cast<float>());
      cloud.colors.push_back({150, 150, 150});
      cloud.labels.push_back(static_cast<std::uint16_t>(SemanticClass::kFloor));
    });
  }
  return cloud;
}

// The scene graph once per subset of the passage strategies, for the ablation bench.
void writeAblation(const pipeline::StructuralPipeline& pipeline, const std::filesystem::path& out) {
  const std::pair<const char*, passages::PassageStrategies> variants[] = {
      {"doors_only", {false, false, true}},   {"traversals_only", {true, false, false}},
      {"openings_only", {false, true, false}}, {"traversals_openings", {true, true, false}}};
  for (const auto& [name, strategies] : variants) {
    io::writeSceneGraph(out / "ablation" / (std::string("scene_graph.") + name + ".json"), pipeline.sceneGraph(strategies));
  }
}

}  // namespace

SceneGraph runMap(const DatasetArgs& dataset, const std::string& out_dir, const io::Config& config,
                  const std::string& poses_file, bool quiet, bool ablation) {
    const auto seq = dataset.open(config.dataset);
    if (config.perception.labels == "required" && !seq->hasLabels()) {
      throw DataError(dataset.path + ": perception.labels is 'required' but the dataset has no label images "
                      "(pass --labels DIR and --class-map FILE)");
    }
    const std::vector<Pose> poses = framePoses(*seq, poses_file, config.dataset.max_time_difference);
    pipeline::StructuralPipeline pipeline(seq->intrinsics(),
                                          {config.perception, config.mapping, config.passages, {}, config.rooms});
    std::vector<io::StampedPose> trajectory;
    std::vector<std::size_t> all(seq->size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    const auto start = std::chrono::steady_clock::now();
    ProgressReporter progress("map", quiet);
    const io::SkippedFrames skipped = io::forEachFrame(
        *seq, all,
        [&](const Frame& frame) {
          pipeline.addFrame(frame, poses[frame.index]);
          trajectory.push_back({frame.timestamp, poses[frame.index]});
        },
        std::ref(progress));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const mapping::Mapper& mapper = pipeline.mapper();
    const SceneGraph graph = pipeline.sceneGraph();
    const double rooms_ms = pipeline.roomMilliseconds();
    const std::filesystem::path out = out_dir;
    io::writeSceneGraph(out / "scene_graph.json", graph);
    io::writeSceneGraphDot(out / "scene_graph.dot", graph);
    io::writeFloorPlanSvg(out / "floorplan.svg", graph, {});
    io::writePly(out / "walls.ply", supportCloud(mapper.map()));
    io::writeTumTrajectory(out / "trajectory.txt", trajectory);
    if (ablation) writeAblation(pipeline, out);

    std::vector<double> total, extract, downsample, planes, integrate, passages, rays;
    for (const auto& p : pipeline.timings()) {
      const auto& t = p.mapping;
      total.push_back(p.total), extract.push_back(t.extract), downsample.push_back(t.downsample);
      planes.push_back(t.planes), integrate.push_back(t.integrate), passages.push_back(p.passages.total);
      rays.push_back(p.passages.rays);
    }
    const passages::PassageStats pstats = pipeline.passages().stats();
    auto stage = [&](const std::vector<double>& v) {
      return nlohmann::json{{"median_ms", percentile(v, 0.5)}, {"p99_ms", percentile(v, 0.99)}};
    };
    const Eigen::Vector3d up = mapper.gravity().up();
    nlohmann::json report = {
        {"format", "lintel-map-report"},
        {"version", 1},
        {"dataset", dataset.path},
        {"frames", seq->size()},
        {"keyframes", graph.keyframes.size()},
        {"path", seq->hasLabels() && config.perception.labels != "off" ? "semantic" : "geometric"},
        {"counts",
         {{"walls", graph.walls.size()}, {"grounds", graph.grounds.size()}, {"doors", graph.doors.size()},
          {"passages", graph.passages.size()}, {"windows", graph.windows.size()}, {"rooms", graph.rooms.size()}}},
        {"passage_evidence",
         {{"crossings", pstats.crossings}, {"openings", pstats.openings}, {"windows", pstats.windows},
          {"deferred_openings", pstats.deferred}, {"rejected_openings", pstats.rejected}}},
        {"gravity", {{"up", {up.x(), up.y(), up.z()}}, {"from_ground", mapper.gravity().fromGround()}}},
        {"skipped_frames", {{"no_valid_depth", skipped.no_valid_depth}}},
        {"seconds", seconds},
        {"rooms_ms", rooms_ms},
        {"per_keyframe",
         {{"total", stage(total)}, {"extract", stage(extract)}, {"downsample", stage(downsample)},
          {"planes", stage(planes)}, {"integrate", stage(integrate)}, {"passages", stage(passages)},
          {"passage_rays", stage(rays)}}}};
    io::writeJson(out / "report.json", report);
    std::printf("map: %zu frames, %zu keyframes (%zu skipped without depth) in %.1f s; per keyframe median %.1f ms, p99 %.1f ms\n",
                seq->size(), graph.keyframes.size(), skipped.count(), seconds, percentile(total, 0.5), percentile(total, 0.99));
    std::printf("map: %zu walls, %zu grounds, %zu doors, %zu passages, %zu windows, %zu rooms -> %s\n",
                graph.walls.size(), graph.grounds.size(), graph.doors.size(), graph.passages.size(),
                graph.windows.size(), graph.rooms.size(), out.string().c_str());
    return graph;
}


void addMapCommand(CLI::App& app) {
  auto args = std::make_shared<MapArgs>();
  CLI::App* cmd = app.add_subcommand("map", "Map walls, grounds, doors, passages and rooms from a posed RGB-D sequence");
  args->dataset.add(*cmd);
  cmd->add_option("--out", args->out, "Output folder")->required();
  cmd->add_option("--poses", args->poses, "Camera poses (TUM trajectory) over the dataset's own");
  cmd->add_flag("--ablation", args->ablation,
                "Also write ablation/scene_graph.<strategies>.json: passages from subsets of the strategies");
  args->common.add(*cmd);
  cmd->callback([args] { runMap(args->dataset, args->out, args->common.loadConfig(), args->poses, args->common.quiet,
                                   args->ablation);
  });
}

}  // namespace lintel::cli
