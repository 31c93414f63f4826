// The alignment file of `lintel bim check --align` and `lintel map --align` (T_model_map, a
// rigid 4 x 4 in JSON; docs/bim.md).
#include "../fuzz_input.hpp"
#include "lintel/bim/model_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "alignment.json");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::bim::readAlignment(file.string()); });
  return 0;
}
