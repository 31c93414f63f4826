// IFC building models (lintel bim info / check / plan, simulate --ifc, map --bim): Lintel's
// checks of the STEP file, IfcPlusPlus's parser (a Debian library, not instrumented: its
// crashes are found, its coverage is not seen), then Lintel's reading of storeys, walls, doors,
// openings and spaces.
#include <string>

#include "../fuzz_input.hpp"
#include "lintel/bim/ifc_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::bim::importIfcText(std::move(text), "fuzz.ifc"); });
  return 0;
}
