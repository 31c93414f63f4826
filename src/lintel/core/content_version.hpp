#pragma once
// Versions for caches of things computed from a container's content: every change takes a
// number never handed out before, process-wide, so two contents never share one, even after a
// container is rebuilt or replaced by another. A copy keeps its original's version: the same
// content. Versions are compared, never printed: their values differ between runs.
#include <atomic>
#include <cstdint>

namespace lintel {

inline std::uint64_t nextContentVersion() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

}  // namespace lintel
