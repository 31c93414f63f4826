#include "lintel/io/frame_stream.hpp"

#include <spdlog/spdlog.h>

namespace lintel::io {

SkippedFrames forEachFrame(const FrameSource& source, const std::vector<std::size_t>& indices,
                           const std::function<void(const Frame&)>& use,
                           const ProgressCallback& progress) {
  SkippedFrames skipped;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const Frame frame = source.read(indices[k]);
    if (frame.validDepthCount() == 0) {
      spdlog::warn("frame {} ({}): no valid depth, skipped", frame.index, frame.name);
      skipped.no_valid_depth.push_back(frame.name);
    } else {
      use(frame);
    }
    if (progress) progress(k + 1, indices.size());
  }
  return skipped;
}

std::vector<std::size_t> evenlySpacedIndices(std::size_t size, std::size_t count) {
  std::vector<std::size_t> out;
  if (count == 0 || count >= size) count = size;
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    out.push_back(count == 1 ? 0 : k * (size - 1) / (count - 1));
  }
  return out;
}

}  // namespace lintel::io
