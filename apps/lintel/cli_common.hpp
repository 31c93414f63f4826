#pragma once
// Options shared by the subcommands, and how they turn into library arguments.
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "lintel/core/scene_graph.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/pipeline/config.hpp"
#include "lintel/sim/simulate.hpp"

namespace lintel::cli {

/// A metric with `decimals` digits, or n/a for one with nothing to measure (docs/evaluation.md).
std::string metricText(double value, int decimals);

/// Checks for option values that would otherwise be read as something else: CLI11 names the
/// option in front of the message ("--duration: must be a finite number >= 0, got 'nan'").
/// A finite number >= 0 (nan and -3 must not fall back to a default).
CLI::Validator nonNegativeFinite();
/// Digits only: an unsigned option must not wrap "-1" around to 2^64 - 1.
CLI::Validator unsignedInteger();
/// A non-empty text ("" would name the current folder).
CLI::Validator nonEmpty();

/// --segmenter FILE.yaml: a segmentation model to label the keyframes (docs/segmentation.md).
void addSegmenterOption(CLI::App& cmd, std::string& file);

/// --config FILE and --quiet.
struct CommonArgs {
  std::string config_file;
  bool quiet = false;

  void add(CLI::App& cmd);
  /// The defaults, or the file's values over them.
  pipeline::Config loadConfig() const;
};

/// --labels, --class-map, --intrinsics: what the user brings over what lies beside the data.
/// With `single_frame` (lintel map), --rgb FILE --depth FILE [--depth-encoding E] stand for a
/// one-frame dataset instead of DATASET.
struct DatasetArgs {
  std::string path;
  std::string labels_dir;
  std::string class_map;
  std::string intrinsics;
  std::string rgb, depth;
  std::string depth_encoding = "linear";

  void add(CLI::App& cmd, bool single_frame = false);
  /// Throws ConfigError when neither or both of DATASET and --rgb/--depth are given.
  std::unique_ptr<io::FileSequence> open(const io::DatasetOptions& options) const;
};

/// Which folders `lintel simulate` may replace: an empty marker (simulate) refuses every
/// non-empty folder unless forced; "ground_truth.json" (the demo) replaces an earlier dataset.
struct ReplacePolicy {
  std::string marker;
  bool force = false;
};

/// `lintel simulate` as a function: renders `plan` with the config's camera, walk, sensor and
/// segmentation sections into `out` (staged, then swapped in whole), with a progress bar
/// unless quiet.
sim::SimulateResult runSimulate(const sim::FloorPlan& plan, const pipeline::Config& config,
                                std::uint64_t seed, const std::string& out, bool quiet,
                                const ReplacePolicy& replace);

/// How `lintel map` runs, beside its dataset and output folder.
struct MapRunArgs {
  std::string poses;  ///< --poses FILE
  bool quiet = false;
  bool ablation = false;
  bool force = false;
  bool strict = false;
  bool track = false;
  bool keyframe_log = false;  ///< --keyframe-log: keyframes.csv beside the map
  /// --structure-factors / --no-structure-factors (over tracking.structure_factors)
  std::optional<bool> structure_factors;
  /// --loop-closure / --no-loop-closure (over tracking.loop_closure)
  std::optional<bool> loop_closure;
  std::string segmenter;    ///< --segmenter FILE.yaml
  std::string save_labels;  ///< --save-labels DIR
  std::string bim;          ///< --bim FILE.ifc: the model as a prior on the passages
  std::string bim_storey;   ///< --bim-storey NAME
  std::string bim_align = "auto";  ///< --align auto|FILE
};

/// `lintel map` as a function, for the demo: maps the dataset, writes every output into out_dir,
/// prints the summary lines, returns the scene graph.
SceneGraph runMap(const DatasetArgs& dataset, const std::string& out_dir,
                  const pipeline::Config& config, const MapRunArgs& run);

}  // namespace lintel::cli
