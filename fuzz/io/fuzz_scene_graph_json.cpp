// scene_graph.json (docs/scene_graph.md) as lintel eval, route, view and bim read it.
#include "../fuzz_input.hpp"
#include "lintel/io/scene_graph_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "scene_graph.json");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readSceneGraph(file); });
  return 0;
}
