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
  std::vector<std::string> unreadable;  ///< why each unreadable frame was skipped (names its file)
  std::size_t count() const { return no_valid_depth.size() + unreadable.size(); }
};

/// Reads the frames `indices` of `source` in order and calls `use` on each. A frame whose depth
/// is entirely invalid, or whose images cannot be read (a corrupt or missing PNG: ParseError or
/// IoError), is skipped with a warning (spdlog) and recorded, never fatal; with `strict` an
/// unreadable frame is rethrown instead. Errors from `use` always propagate.
SkippedFrames forEachFrame(const FrameSource& source, const std::vector<std::size_t>& indices,
                           const std::function<void(const Frame&)>& use,
                           const ProgressCallback& progress = {}, bool strict = false);

/// `count` indices spread evenly over [0, size) (all of them when count is 0 or >= size).
std::vector<std::size_t> evenlySpacedIndices(std::size_t size, std::size_t count);

}  // namespace lintel::io
