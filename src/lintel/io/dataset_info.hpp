#pragma once
#include <cstddef>
#include <string>

#include "lintel/core/progress.hpp"
#include "lintel/io/frame_source.hpp"

namespace lintel::io {

/// What `lintel info` reports about a dataset.
struct DatasetSummary {
  std::string format;
  std::size_t frames = 0;
  CameraIntrinsics intrinsics;
  std::size_t posed_frames = 0;
  bool labels = false;
  std::size_t sampled_frames = 0;        ///< frames read for the depth statistics
  std::size_t frames_without_depth = 0;  ///< sampled frames with no valid depth (skipped)
  double valid_fraction = 0.0;           ///< valid depth pixels / all pixels of the sampled frames
  double depth_min = 0.0, depth_median = 0.0, depth_max = 0.0;  ///< metres, over valid pixels
  double duration = 0.0;  ///< seconds from the first to the last timestamp
};

/// Reads `sample_frames` frames spread over the sequence (0 = all) for depth statistics.
DatasetSummary summarizeDataset(const FileSequence& source, std::size_t sample_frames,
                                const ProgressCallback& progress = {});

}  // namespace lintel::io
