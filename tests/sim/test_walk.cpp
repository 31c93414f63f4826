#include <gtest/gtest.h>

#include "lintel/sim/presets.hpp"
#include "lintel/sim/scene.hpp"
#include "lintel/sim/walk.hpp"

namespace lintel::sim {
namespace {

// Checks every step of the walk against every wall: a step that crosses a wall's centreline
// must do so inside a traversable opening, clear of its edges.
void expectCrossesOnlyThroughOpenings(const FloorPlan& plan, const Walk& walk,
                                      const std::string& what) {
  for (std::size_t i = 0; i + 1 < walk.poses.size(); ++i) {
    const Eigen::Vector2d a = walk.poses[i].translation().head<2>(),
                          b = walk.poses[i + 1].translation().head<2>();
    for (std::size_t wi = 0; wi < plan.walls.size(); ++wi) {
      const Wall& w = plan.walls[wi];
      const double sa = w.normal().dot(a - w.start), sb = w.normal().dot(b - w.start);
      if (sa * sb > 0) continue;
      const Eigen::Vector2d x = a + (b - a) * (sa / (sa - sb + 1e-300));
      const double u = w.direction().dot(x - w.start);
      if (u < -w.thickness / 2 || u > w.length() + w.thickness / 2) continue;
      bool through_opening = false;
      for (const auto& o : plan.openings) {
        through_opening |=
            o.wall == wi && o.traversable() && std::abs(u - o.offset) < o.width / 2 - 0.1;
      }
      EXPECT_TRUE(through_opening)
          << what << ": frame " << i << " crosses wall " << w.id << " at u = " << u;
    }
  }
}

TEST(Walk, NeverPassesThroughWallsClosedDoorsOrObjects) {
  for (const auto& name : presetNames()) {
    // The storey's whole tour is long (tens of minutes): two seeds of it.
    const std::uint64_t seeds = name == "storey" ? 2 : 6;
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      const FloorPlan plan = makePreset(name, seed);
      const Walk walk = planWalk(plan, WalkOptions{}, 30.0, seed);
      ASSERT_GT(walk.poses.size(), 300u) << name << seed;
      // The scale walk (issue 17) is its first 10 minutes: the whole tour is longer.
      if (name == "storey") {
        EXPECT_GT(walk.timestamps.back(), 600.0) << seed;
      }
      expectCrossesOnlyThroughOpenings(plan, walk, name + std::to_string(seed));
      std::vector<Surface> surfaces;
      const auto boxes = buildBoxes(plan, surfaces);
      EXPECT_NO_THROW(checkWalk(walk, boxes, surfaces)) << name << seed;
    }
  }
}

TEST(Walk, SpeedHeightAndOrientationStayNatural) {
  const FloorPlan plan = makePreset("office", 3);
  const Walk walk = planWalk(plan, WalkOptions{}, 30.0, 3);
  double max_speed = 0, path = 0;
  for (std::size_t i = 0; i + 1 < walk.poses.size(); ++i) {
    const double step =
        (walk.poses[i + 1].translation() - walk.poses[i].translation()).head<2>().norm();
    max_speed = std::max(max_speed, step * 30.0);
    path += step;
  }
  EXPECT_LE(max_speed, 1.0);
  const double mean_moving_speed = path / walk.timestamps.back();
  EXPECT_GT(mean_moving_speed, 0.2);
  for (const auto& T : walk.poses) {
    EXPECT_GE(T.translation().z(), 1.2);
    EXPECT_LE(T.translation().z(), 1.6);
    const Eigen::Vector3d forward = T.linear().col(2);
    EXPECT_LT(std::abs(forward.z()), std::sin(20 * M_PI / 180));  // looking mostly ahead
    EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-9);
  }
}

TEST(Walk, CrossesEveryReachableTraversableOpeningOfTheOffice) {
  const FloorPlan plan = makePreset("office", 2);
  const Walk walk = planWalk(plan, WalkOptions{}, 30.0, 2);
  for (const auto& o : plan.openings) {
    if (!o.traversable()) continue;
    const Wall& w = plan.walls[o.wall];
    bool crossed = false;
    for (std::size_t i = 0; i + 1 < walk.poses.size(); ++i) {
      const double sa = w.normal().dot(walk.poses[i].translation().head<2>() - w.start);
      const double sb = w.normal().dot(walk.poses[i + 1].translation().head<2>() - w.start);
      crossed |= sa * sb < 0;
    }
    EXPECT_TRUE(crossed) << o.id;
  }
}

}  // namespace
}  // namespace lintel::sim
