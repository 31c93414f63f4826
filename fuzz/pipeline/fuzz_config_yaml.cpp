// --config FILE.yaml: every section of the configuration (docs/config.md).
#include "../fuzz_input.hpp"
#include "lintel/pipeline/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "config.yaml");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::pipeline::loadConfig(file); });
  return 0;
}
