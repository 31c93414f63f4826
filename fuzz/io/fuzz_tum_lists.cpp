// The TUM layout's lists (rgb.txt, depth.txt; lintel info, map): the input is rgb.txt, and
// depth.txt the same text with rgb/ turned into depth/, in a dataset folder that holds one real
// colour and one real depth image, so that lines naming them reach the association of colour to
// depth by timestamp.
#include "../fuzz_input.hpp"
#include "dataset_images.hpp"
#include "lintel/io/frame_source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto rgb_list = lintel::fuzz::inputFile(data, size, "tum/rgb.txt");
  const auto root = rgb_list.parent_path();
  lintel::fuzz::writeFrameImagesOnce(root);
  std::string depth(reinterpret_cast<const char*>(data), size);
  for (std::size_t at = depth.find("rgb/"); at != std::string::npos; at = depth.find("rgb/", at + 6))
    depth.replace(at, 4, "depth/");
  lintel::fuzz::inputFile(reinterpret_cast<const std::uint8_t*>(depth.data()), depth.size(), "tum/depth.txt");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::openDataset(root, lintel::io::DatasetOptions{}); });
  return 0;
}
