#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "lintel/core/progress.hpp"
#include "lintel/io/frame_source.hpp"

namespace lintel::io {

/// Frames that were not processed, and why.
struct SkippedFrames {
  std::vector<std::string> no_valid_depth;  ///< names of frames whose depth is entirely invalid
  std::size_t count() const { return no_valid_depth.size(); }
};

/// Reads the frames `indices` of `source` in order and calls `use` on each. A frame whose depth
/// is entirely invalid is skipped with a warning (spdlog) and recorded, never fatal; every other
/// read error propagates.
SkippedFrames forEachFrame(const FrameSource& source, const std::vector<std::size_t>& indices,
                           const std::function<void(const Frame&)>& use,
                           const ProgressCallback& progress = {});

/// `count` indices spread evenly over [0, size) (all of them when count is 0 or >= size).
std::vector<std::size_t> evenlySpacedIndices(std::size_t size, std::size_t count);

}  // namespace lintel::io
