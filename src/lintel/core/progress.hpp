#pragma once
#include <cstddef>
#include <functional>

namespace lintel {

/// Called by long-running library work after each unit (frames done, total). The library never
/// prints progress itself; the CLI turns this into a progress bar.
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

}  // namespace lintel
