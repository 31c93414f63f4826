#pragma once
// Building models made in code for the bim tests: a wall or a rectangular space at a time.
#include <string>

#include "lintel/bim/building_model.hpp"

namespace lintel::bim::test {

/// A 2.7 m wall on the first storey from a to b; returns its index.
inline std::size_t addWall(BuildingModel& m, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           double thickness) {
  BimWall w;
  w.id = "wall" + std::to_string(m.walls.size());
  w.start = a, w.end = b, w.thickness = thickness, w.top = 2.7;
  m.walls.push_back(w);
  return m.walls.size() - 1;
}

/// A rectangular space on the first storey; returns its index.
inline std::size_t addSpace(BuildingModel& m, double x0, double y0, double x1, double y1,
                            const std::string& name = "") {
  BimSpace s;
  s.id = "space" + std::to_string(m.spaces.size());
  s.long_name = name;
  s.footprint = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  m.spaces.push_back(s);
  return m.spaces.size() - 1;
}

}  // namespace lintel::bim::test
