// lintel simulate: a procedural (or given) building, a walk through it, rendered RGB-D with
// labels and the exact ground truth, in the TUM layout that `lintel info` and `lintel map` read.
#include <cstdio>

#include <spdlog/spdlog.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "lintel/bim/ifc_import.hpp"
#include "lintel/bim/storey_plan.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/output_folder.hpp"
#include "lintel/sim/floorplan_json.hpp"
#include "lintel/sim/presets.hpp"
#include "lintel/sim/simulate.hpp"
#include "progress.hpp"

namespace lintel::cli {

namespace {
struct SimulateArgs {
  CommonArgs common;
  std::string preset = "office";
  std::string floorplan;
  std::string ifc;
  std::string storey;
  std::uint64_t seed = 1;
  std::string out;
  double duration = -1;
  bool no_noise = false;
  bool imperfect_labels = false;
  bool force = false;
};
sim::FloorPlan planOf(const SimulateArgs& args, const pipeline::Config& config) {
  if (!args.ifc.empty() && !args.floorplan.empty()) {
    throw ConfigError("give --floorplan or --ifc, not both");
  }
  if (!args.storey.empty() && args.ifc.empty()) throw ConfigError("--storey needs --ifc");
  if (!args.floorplan.empty()) return sim::readFloorPlan(args.floorplan);
  if (args.ifc.empty()) return sim::makePreset(args.preset, args.seed);
  const bim::BuildingModel model = bim::importIfc(args.ifc);
  const std::size_t storey = bim::chosenStorey(model, args.storey);
  bim::StoreyPlan storey_plan =
      bim::walkableStoreyPlan(model, storey, args.seed, config.walk, config.camera.fps);
  for (const auto& note : storey_plan.notes) spdlog::warn("{}: {}", args.ifc, note);
  return std::move(storey_plan.plan);
}

}  // namespace

sim::SimulateResult runSimulate(const sim::FloorPlan& plan, const pipeline::Config& config,
                                std::uint64_t seed, const std::string& out, bool quiet,
                                const ReplacePolicy& replace) {
  io::OutputFolder folder(out, replace.marker, replace.force);
  sim::SimulateOptions options;
  options.camera = config.camera;
  options.walk = config.walk;
  options.sensor = config.sensor;
  options.segmentation = config.segmentation;
  options.seed = seed;
  ProgressReporter progress("simulate", quiet);
  sim::SimulateResult result;
  folder.write([&](const std::filesystem::path& staging) {
    result = sim::simulateSequence(plan, options, staging, std::ref(progress));
  });
  folder.commit();
  return result;
}

void addSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd =
      app.add_subcommand("simulate", "Render a walk through a building, with exact ground truth");
  cmd->add_option("--preset", args->preset, "office, apartment, single-room or storey (an office storey of about 100 rooms)")
      ->capture_default_str();
  cmd->add_option("--floorplan", args->floorplan,
                  "A floor-plan JSON (docs/floorplan.md) instead of a preset");
  cmd->add_option("--ifc", args->ifc,
                  "A storey of an IFC building model instead of a preset (docs/bim.md)");
  cmd->add_option("--storey", args->storey,
                  "With --ifc: the storey's name (default: the one with the most doors)");
  cmd->add_option("--seed", args->seed, "Seed of the building, the walk and the noise")
      ->capture_default_str()
      ->check(unsignedInteger());
  cmd->add_option("--out", args->out, "Output folder")->required()->check(nonEmpty());
  cmd->add_option("--duration", args->duration,
                  "Seconds of walk (0 = the whole tour; default walk.duration)")
      ->check(nonNegativeFinite());
  cmd->add_flag("--force", args->force, "Replace --out even when it is a non-empty folder");
  cmd->add_flag("--no-noise", args->no_noise, "Exact depth and colour (sensor.enabled = false)");
  cmd->add_flag("--imperfect-labels", args->imperfect_labels,
                "Segmentation imperfection on (segmentation.enabled)");
  args->common.add(*cmd);
  cmd->callback([args] {
    pipeline::Config config = args->common.loadConfig();
    if (args->no_noise) config.sensor.enabled = false;
    if (args->imperfect_labels) config.segmentation.enabled = true;
    if (args->duration >= 0) config.walk.duration = args->duration;
    const sim::FloorPlan plan = planOf(*args, config);
    const auto r =
        runSimulate(plan, config, args->seed, args->out, args->common.quiet, {"", args->force});
    const auto& gt = r.ground_truth;
    int crossed = 0;
    for (const auto& p : gt.passages) crossed += p.crossed ? 1 : 0;
    std::printf("simulate: %s: %zu frames (%.1f s of walk) in %.1f s (%.1f frames/s) -> %s\n",
                plan.name.c_str(), r.frames, r.walk_seconds, r.wall_seconds,
                r.frames / std::max(r.wall_seconds, 1e-9), args->out.c_str());
    std::printf(
        "simulate: %zu walls, %zu doors, %zu passages (%d crossed), %zu windows, %zu objects, %zu "
        "rooms\n",
        gt.walls.size(), gt.doors.size(), gt.passages.size(), crossed, gt.windows.size(),
        gt.objects.size(), gt.rooms.size());
  });
}

}  // namespace lintel::cli
