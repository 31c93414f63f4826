#include "lintel/io/dataset_info.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lintel/io/frame_stream.hpp"

namespace lintel::io {

namespace {
// The median comes from a 1 mm histogram up to 100 m: exact to a millimetre, constant memory.
constexpr double kBinSize = 0.001;
constexpr std::size_t kBins = 100000;
}  // namespace

DatasetSummary summarizeDataset(const FileSequence& source, std::size_t sample_frames,
                                const ProgressCallback& progress) {
  DatasetSummary s;
  s.format = source.format();
  s.frames = source.size();
  s.intrinsics = source.intrinsics();
  s.posed_frames = source.posedFrameCount();
  s.labels = source.hasLabels();
  const auto& frames = source.index().frames;
  s.duration = frames.back().timestamp - frames.front().timestamp;

  std::vector<std::uint64_t> histogram(kBins, 0);
  std::uint64_t valid = 0, pixels = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  const auto indices = evenlySpacedIndices(source.size(), sample_frames);
  const SkippedFrames skipped = forEachFrame(
      source, indices,
      [&](const Frame& frame) {
        for (int r = 0; r < frame.depth.rows; ++r) {
          const float* row = frame.depth.ptr<float>(r);
          for (int c = 0; c < frame.depth.cols; ++c) {
            const double z = row[c];
            if (!(z > 0.0) || !std::isfinite(z)) continue;
            ++valid;
            lo = std::min(lo, z);
            hi = std::max(hi, z);
            ++histogram[std::min(kBins - 1, static_cast<std::size_t>(z / kBinSize))];
          }
        }
      },
      progress, /*strict=*/true);  // a summary names the first unreadable frame as the error
  pixels = static_cast<std::uint64_t>(indices.size()) * s.intrinsics.width * s.intrinsics.height;
  s.sampled_frames = indices.size();
  s.frames_without_depth = skipped.count();
  s.valid_fraction = pixels ? static_cast<double>(valid) / static_cast<double>(pixels) : 0.0;
  if (valid > 0) {
    s.depth_min = lo;
    s.depth_max = hi;
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < kBins; ++b) {
      seen += histogram[b];
      if (2 * seen >= valid) {
        s.depth_median = (static_cast<double>(b) + 0.5) * kBinSize;
        break;
      }
    }
  }
  return s;
}

}  // namespace lintel::io
