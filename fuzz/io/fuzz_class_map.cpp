// --class-map FILE.yaml (label value -> Lintel class).
#include "../fuzz_input.hpp"
#include "lintel/io/class_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "class_map.yaml");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readClassMap(file); });
  return 0;
}
