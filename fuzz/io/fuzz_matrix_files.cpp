// 3DMatch / 7-Scenes text matrices: camera-intrinsics.txt (3 x 3 K) and frame-N.pose.txt
// (4 x 4 camera-to-world, rigid). The same input through both readers.
#include "../fuzz_input.hpp"
#include "lintel/io/camera_yaml.hpp"
#include "lintel/io/trajectory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "matrix.txt");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readIntrinsicsMatrixFile(file); });
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readPoseMatrixFile(file); });
  return 0;
}
