// walls.ply (lintel view --ply): binary little-endian PLY.
#include "../fuzz_input.hpp"
#include "lintel/io/ply.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "walls.ply");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readPly(file); });
  return 0;
}
