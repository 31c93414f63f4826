// associations.txt (the TUM tools' "t_rgb rgb_file t_depth depth_file" lines, either pair
// first; lintel info, map): the input is the file, in a dataset folder that holds one real
// colour and one real depth image, so lines that name them reach the frame index.
#include "../fuzz_input.hpp"
#include "dataset_images.hpp"
#include "lintel/io/frame_source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto list = lintel::fuzz::inputFile(data, size, "assoc/associations.txt");
  const auto root = list.parent_path();
  lintel::fuzz::writeFrameImagesOnce(root);
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::openDataset(root, lintel::io::DatasetOptions{}); });
  return 0;
}
