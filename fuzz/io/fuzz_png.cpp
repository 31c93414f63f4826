// PNG frames: Lintel's chunk check, then the decoders of colour, depth and label images.
#include "../fuzz_input.hpp"
#include "lintel/io/image_io.hpp"
#include "lintel/io/png_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<unsigned char> bytes(data, data + size);
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::checkPngStructure(bytes, "frame.png"); });
  const auto file = lintel::fuzz::inputFile(data, size, "frame.png");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readColorImage(file); });
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readDepthImage(file, 5000.0); });
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readIndexImage(file); });
  return 0;
}
