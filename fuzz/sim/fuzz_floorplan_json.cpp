// floor-plan JSON (lintel simulate --floorplan, docs/floorplan.md).
#include "../fuzz_input.hpp"
#include "lintel/sim/floorplan_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "floorplan.json");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::sim::readFloorPlan(file); });
  return 0;
}
