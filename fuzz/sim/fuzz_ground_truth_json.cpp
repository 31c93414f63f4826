// ground_truth.json (lintel eval).
#include "../fuzz_input.hpp"
#include "lintel/sim/ground_truth_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "ground_truth.json");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::sim::readGroundTruth(file); });
  return 0;
}
