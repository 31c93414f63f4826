#include <cmath>

#include <gtest/gtest.h>

#include "../sim/sim_fixtures.hpp"
#include "lintel/perception/organized_planes.hpp"
#include "lintel/sim/renderer.hpp"

namespace lintel::perception {
namespace {

TEST(OrganizedPlanes, FindsTheWallsFloorAndCeilingOfARoom) {
  const sim::FloorPlan plan = test::boxRoomPlan();
  const sim::Scene scene(plan);
  const CameraIntrinsics cam{320, 240, 262.5, 262.5, 159.5, 119.5, 5000.0};
  sim::SensorOptions sensor;  // Kinect noise on
  const sim::Renderer renderer(scene, cam, sensor, sim::SegmentationOptions{}, 3);
  // Looking into the corner x = 3.94, y = 2.94 from the middle of the room, once tilted down
  // (floor in view) and once up (ceiling in view).
  std::vector<PlaneSegment> planes;
  for (double pitch : {30.0, -30.0}) {
    Pose T = test::levelCamera({1.5, 1.2, 1.4}, std::atan2(1.5, 2.2));
    T.linear() = T.linear() *
                 Eigen::AngleAxisd(pitch * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const sim::RenderedFrame f = renderer.render(T, 0);
    for (auto& s : extractOrganizedPlanes(f.depth, cam, T)) planes.push_back(std::move(s));
  }
  struct Expected {
    Eigen::Vector3d n;
    double d;
    bool found;
  };
  std::vector<Expected> expected = {{{1, 0, 0}, -3.94, false},
                                    {{0, 1, 0}, -2.94, false},
                                    {{0, 0, 1}, 0.0, false},
                                    {{0, 0, 1}, -2.7, false}};
  for (const auto& s : planes) {
    for (auto& e : expected) {
      if (areCoplanar(s.plane, Plane{e.n, e.d}, 2.0 * M_PI / 180, 0.03)) e.found = true;
    }
    // Every plane found is one of the room's surfaces.
    bool known = false;
    for (const auto& e : expected)
      known |= areCoplanar(s.plane, Plane{e.n, e.d}, 5.0 * M_PI / 180, 0.06);
    EXPECT_TRUE(known) << s.plane.n.transpose() << " " << s.plane.d;
  }
  for (const auto& e : expected) EXPECT_TRUE(e.found) << e.n.transpose() << " " << e.d;
}

}  // namespace
}  // namespace lintel::perception
