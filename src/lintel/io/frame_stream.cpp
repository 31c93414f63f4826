#include "lintel/io/frame_stream.hpp"

#include <optional>

#include <spdlog/spdlog.h>

#include "lintel/core/error.hpp"

namespace lintel::io {

namespace {

// One frame from disk; an unreadable one (a corrupt or missing image) is recorded and skipped
// with a warning, or rethrown when `strict`.
std::optional<Frame> readOrSkip(const FrameSource& source, std::size_t index, bool strict,
                                SkippedFrames& skipped) {
  try {
    return source.read(index);
  } catch (const ParseError& e) {
    if (strict) throw;
    spdlog::warn("frame {} skipped: {}", index, e.what());
    skipped.unreadable.push_back(e.what());
  } catch (const IoError& e) {
    if (strict) throw;
    spdlog::warn("frame {} skipped: {}", index, e.what());
    skipped.unreadable.push_back(e.what());
  }
  return std::nullopt;
}

}  // namespace

SkippedFrames forEachFrame(const FrameSource& source, const std::vector<std::size_t>& indices,
                           const std::function<void(const Frame&)>& use,
                           const ProgressCallback& progress, bool strict) {
  SkippedFrames skipped;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const std::optional<Frame> read = readOrSkip(source, indices[k], strict, skipped);
    if (progress) progress(k + 1, indices.size());
    if (!read) continue;
    const Frame& frame = *read;
    if (frame.validDepthCount() == 0) {
      spdlog::warn("frame {} ({}): no valid depth, skipped", frame.index, frame.name);
      skipped.no_valid_depth.push_back(frame.name);
    } else {
      use(frame);
    }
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
