#pragma once
// The dataset harnesses' folder: one real colour image (rgb/1.png) and one real depth image
// (depth/1.png), so that list lines naming them reach the frame index. Written once per
// process: every input of a harness uses the same folder.
#include <filesystem>

#include <opencv2/core.hpp>

#include "lintel/io/image_io.hpp"

namespace lintel::fuzz {

inline void writeFrameImagesOnce(const std::filesystem::path& root) {
  static const bool written = [&] {
    lintel::io::writePng(root / "rgb" / "1.png", cv::Mat(3, 4, CV_8UC3, cv::Scalar(10, 20, 30)));
    lintel::io::writePng(root / "depth" / "1.png", cv::Mat(3, 4, CV_16UC1, cv::Scalar(5000)));
    return true;
  }();
  (void)written;
}

}  // namespace lintel::fuzz
