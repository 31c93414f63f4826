// lintel map DATASET --out DIR: posed RGB-D frames in; walls, grounds, doors, passages, windows
// and rooms out, as a scene graph with its point support, a Graphviz and a floor-plan picture,
// the trajectory and a report. The work is pipeline::mapDataset; this file parses and prints.
#include <cstdio>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "lintel/bim/ifc_import.hpp"
#include "lintel/bim/model_check.hpp"
#include "lintel/bim/storey_plan.hpp"
#include "commands.hpp"
#include "lintel/io/output_folder.hpp"
#include "lintel/pipeline/map_dataset.hpp"
#include "progress.hpp"

namespace lintel::cli {

namespace {

struct MapArgs {
  CommonArgs common;
  DatasetArgs dataset;
  std::string out;
  MapRunArgs run;
};

void printSummary(const pipeline::MapDatasetResult& r, const std::string& out,
                  const std::string& segmenter) {
  const io::MapReport& report = r.report;
  const SceneGraph& g = r.graph;
  const io::StageMilliseconds total = report.per_keyframe.count("total")
                                          ? report.per_keyframe.at("total")
                                          : io::StageMilliseconds{};
  std::string skipped = std::to_string(r.skipped.no_valid_depth.size()) + " skipped without depth";
  if (!r.skipped.unreadable.empty())
    skipped += ", " + std::to_string(r.skipped.unreadable.size()) + " unreadable";
  std::printf(
      "map: %zu frames, %zu keyframes (%s) in %.1f s; per keyframe median %.1f ms, p99 %.1f ms\n",
      report.frames, report.keyframes, skipped.c_str(), report.seconds, total.median, total.p99);
  if (report.tracking) {
    const auto& c = report.tracking->counts;
    std::printf(
        "map: poses from Lintel's tracker: %zu of %zu frames tracked (%zu lost, %zu relocalised), "
        "%zu tracker "
        "keyframes; %.1f ms per frame (median)\n",
        c.at("tracked"), c.at("frames"), c.at("frames_lost"), c.at("relocalisations"),
        c.at("keyframes"), report.tracking->ms.at("per_frame_median"));
  }
  if (report.per_keyframe.count("segmentation")) {
    std::printf("map: segmenter %s on %zu keyframes, median %.1f ms per keyframe\n",
                segmenter.c_str(), report.keyframes, report.per_keyframe.at("segmentation").median);
  }
  std::printf(
      "map: %zu walls, %zu grounds, %zu doors, %zu passages, %zu windows, %zu rooms -> %s\n",
      g.walls.size(), g.grounds.size(), g.doors.size(), g.passages.size(), g.windows.size(),
      g.rooms.size(), out.c_str());
}

// lintel map --bim: passages the model has gain its door ids and confidence (docs/bim.md).
void applyModel(const bim::BuildingModel& model, const std::optional<bim::PlanAlignment>& given,
                const MapRunArgs& run, SceneGraph& graph) {
  const std::size_t storey = bim::chosenStorey(model, run.bim_storey);
  const bim::PlanAlignment alignment = given ? *given : bim::alignToModel(graph, model, storey);
  const bim::CheckReport report = bim::checkMap(graph, model, storey, alignment);
  const std::size_t matched = bim::applyModelPrior(graph, report, model);
  if (!run.quiet) {
    std::printf("map: %zu of %zu passages match the model's doors and openings (bim_id in "
                "scene_graph.json); alignment residual %.3f m; lintel bim check for the rest\n",
                matched, graph.passages.size(), alignment.residual_m);
  }
}

}  // namespace

SceneGraph runMap(const DatasetArgs& dataset, const std::string& out_dir,
                  const pipeline::Config& config, const MapRunArgs& run) {
  // The outputs go to a staging folder first, swapped in when all are written: the folder holds
  // either the previous map or this one, and an unwritable place is found before the mapping.
  io::OutputFolder out(out_dir, "report.json", run.force);
  const auto seq = dataset.open(config.dataset);
  ProgressReporter progress("map", run.quiet);
  pipeline::Config used = config;
  if (run.structure_factors) used.tracking.structure_factors = *run.structure_factors;
  if (run.loop_closure) used.tracking.loop_closure = *run.loop_closure;
  // The model (and its alignment file) is read before the mapping, so a bad one fails first.
  std::optional<bim::BuildingModel> model;
  std::optional<bim::PlanAlignment> given_alignment;
  if (!run.bim.empty()) {
    model = bim::importIfc(run.bim);
    if (run.bim_align != "auto") given_alignment = bim::readAlignment(run.bim_align);
  }
  pipeline::MapDatasetResult result = pipeline::mapDataset(
      *seq, used,
      {run.poses, run.track, std::ref(progress), run.strict, run.segmenter, run.save_labels});
  if (model) applyModel(*model, given_alignment, run, result.graph);
  out.write([&](const std::filesystem::path& staging) {
    pipeline::writeMapOutputs(staging, result, run.ablation);
    if (run.keyframe_log) pipeline::writeKeyframeLog(staging / "keyframes.csv", result);
  });
  out.commit();
  printSummary(result, out_dir, run.segmenter);
  return std::move(result.graph);
}

void addMapCommand(CLI::App& app) {
  auto args = std::make_shared<MapArgs>();
  CLI::App* cmd = app.add_subcommand("map",
                                     "Map walls, grounds, doors, passages and rooms from a posed "
                                     "RGB-D sequence (or one RGB-D pair)");
  args->dataset.add(*cmd, /*single_frame=*/true);
  cmd->add_option("--out", args->out, "Output folder")->required();
  MapRunArgs& run = args->run;
  cmd->add_option("--poses", run.poses, "Camera poses (TUM trajectory) over the dataset's own");
  cmd->add_flag("--track", run.track,
                "Track with Lintel's own RGB-D tracker even when the dataset has poses (it does "
                "when it has none)");
  // Callbacks, not add_flag on the optional: CLI11 (2.1) sets an optional<bool> flag to false
  // when neither spelling is given, which silently turned these defaults off.
  cmd->add_flag_callback("--structure-factors", [&run] { run.structure_factors = true; },
                         "On the tracker: walls, grounds and doors in the back end's adjustment "
                         "(over tracking.structure_factors, on by default)");
  cmd->add_flag_callback("--no-structure-factors", [&run] { run.structure_factors = false; },
                         "... or not (the ablation)");
  cmd->add_flag_callback("--loop-closure", [&run] { run.loop_closure = true; },
                         "On the tracker: close loops (a pose graph when an old keyframe is seen "
                         "again; over tracking.loop_closure, on by default)");
  cmd->add_flag_callback("--no-loop-closure", [&run] { run.loop_closure = false; },
                         "... or not (the ablation)");
  cmd->add_flag("--force", run.force,
                "Replace --out even when it is a non-empty folder that holds no earlier map");
  cmd->add_flag("--keyframe-log", run.keyframe_log,
                "Also write keyframes.csv: per keyframe, the map's size and each stage's ms");
  cmd->add_flag("--strict", run.strict, "Stop at an unreadable frame instead of skipping it");
  cmd->add_flag(
      "--ablation", run.ablation,
      "Also write ablation/scene_graph.<strategies>.json: passages from subsets of the strategies");
  addSegmenterOption(*cmd, run.segmenter);
  cmd->add_option(
         "--save-labels", run.save_labels,
         "Write the segmenter's keyframe labels into this folder, for a later --labels DIR")
      ->check(nonEmpty());
  cmd->add_option("--bim", run.bim,
                  "An IFC model of the building: passages it has get its door ids and more "
                  "confidence (docs/bim.md)");
  cmd->add_option("--bim-storey", run.bim_storey,
                  "With --bim: the storey mapped (default: the one with the most doors)");
  cmd->add_option("--align", run.bim_align,
                  "With --bim: auto (from the walls) or a JSON file with T_model_map")
      ->capture_default_str();
  args->common.add(*cmd);
  cmd->callback([args] {
    args->run.quiet = args->common.quiet;
    runMap(args->dataset, args->out, args->common.loadConfig(), args->run);
  });
}

}  // namespace lintel::cli
