// --segmenter FILE.yaml (the model's input size, mean, classes, ...).
#include "../fuzz_input.hpp"
#include "lintel/io/segmenter_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "segmenter.yaml");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readSegmenterYaml(file); });
  return 0;
}
