// TUM trajectories (--poses, eval-trajectory, view --trajectory).
#include "../fuzz_input.hpp"
#include "lintel/io/trajectory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lintel::fuzz::inputFile(data, size, "trajectory.txt");
  lintel::fuzz::expectOnlyLintelErrors([&] { lintel::io::readTumTrajectory(file); });
  return 0;
}
