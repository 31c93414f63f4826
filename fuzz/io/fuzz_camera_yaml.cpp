// camera.yaml beside a dataset (intrinsics, depth scale).
#include "../fuzz_input.hpp"
#include "lintel/io/camera_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "camera.yaml");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readCameraYaml(file); });
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readCameraYamlDepthScale(file); });
  return 0;
}
