#include "lintel/core/frame.hpp"

#include <cmath>

namespace lintel {

std::size_t Frame::validDepthCount() const {
  std::size_t n = 0;
  for (int r = 0; r < depth.rows; ++r) {
    const float* row = depth.ptr<float>(r);
    for (int c = 0; c < depth.cols; ++c) n += (row[c] > 0.0f && std::isfinite(row[c])) ? 1 : 0;
  }
  return n;
}

}  // namespace lintel
