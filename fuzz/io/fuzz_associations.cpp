// associations.txt (the TUM tools' "t_rgb rgb_file t_depth depth_file" lines, either pair
// first; lintel info, map): the input is the file, in a dataset folder that holds one real
// colour and one real depth image, so lines that name them reach the frame index.
#include <opencv2/core.hpp>

#include "../fuzz_input.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto list = lintel::fuzz::inputFile(data, size, "assoc/associations.txt");
  const auto root = list.parent_path();
  static const bool images = [&] {
    lintel::io::writePng(root / "rgb" / "1.png", cv::Mat(3, 4, CV_8UC3, cv::Scalar(10, 20, 30)));
    lintel::io::writePng(root / "depth" / "1.png", cv::Mat(3, 4, CV_16UC1, cv::Scalar(5000)));
    return true;
  }();
  (void)images;
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::openDataset(root, lintel::io::DatasetOptions{}); });
  return 0;
}
