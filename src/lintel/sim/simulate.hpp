#pragma once
// `lintel simulate`: render a walk through a floor plan and write a TUM RGB-D sequence with
// semantic and instance images, the floor plan and the exact ground truth.
#include <cstdint>
#include <filesystem>

#include "lintel/core/camera.hpp"
#include "lintel/core/progress.hpp"
#include "lintel/io/frame_sink.hpp"
#include "lintel/sim/floorplan.hpp"
#include "lintel/sim/ground_truth.hpp"
#include "lintel/sim/sim_options.hpp"
#include "lintel/sim/walk.hpp"

namespace lintel::sim {

struct SimulateOptions {
  CameraOptions camera;
  WalkOptions walk;
  SensorOptions sensor;
  SegmentationOptions segmentation;
  std::uint64_t seed = 1;
  int png_compression = 1;        ///< zlib level of the written PNGs (speed over size)
  double default_duration = 0.0;  ///< used when walk.duration is 0 (0: the whole tour)
};

struct SimulateResult {
  std::size_t frames = 0;
  double walk_seconds = 0.0;  ///< length of the walk
  double wall_seconds = 0.0;  ///< time it took, rendering and writing
  GroundTruth ground_truth;
};

CameraIntrinsics intrinsicsOf(const CameraOptions& camera);

/// Renders the walk's frames into `sink` (labels, instance ids and the true pose with each frame)
/// and returns the ground truth. Throws DataError when the walk would run into something
/// (checkWalk).
SimulateResult renderSequence(const FloorPlan& plan, const SimulateOptions& options,
                              io::FrameSink& sink, const ProgressCallback& progress = {});

/// Writes the sequence into `out` (created if needed) as a TUM RGB-D folder
/// (io::TumFolderWriter), then floorplan.json and, last, ground_truth.json. Throws DataError when
/// the walk would run into something (checkWalk), IoError when the folder cannot be written.
SimulateResult simulateSequence(const FloorPlan& plan, const SimulateOptions& options,
                                const std::filesystem::path& out,
                                const ProgressCallback& progress = {});

/// The ground truth of a walk through a plan, given per-frame observation counts (computed by
/// simulateSequence; exposed for tests).
GroundTruth groundTruthOf(const FloorPlan& plan, const Walk& walk);

}  // namespace lintel::sim
