#include <cmath>
#include <functional>
#include <optional>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "lintel/core/angles.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/passages/openings.hpp"
#include "lintel/passages/passage_detector.hpp"
#include "lintel/passages/traversal.hpp"
#include "lintel/passages/wall_evidence.hpp"

namespace lintel::passages {
namespace {

const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();
// The wall y = 2, its normal towards the camera side (y < 2).
const Plane kWallPlane{Eigen::Vector3d(0, -1, 0), 2.0};

// ---- Strategy I ----------------------------------------------------------------------------

std::vector<Crossing> crossingsAlong(const std::vector<double>& ys,
                                     const PassageOptions& options = {}) {
  TraversalTracker tracker(options);
  for (std::size_t k = 0; k < ys.size(); ++k) tracker.observe(0, kWallPlane, {0.5, ys[k], 1.4}, k);
  return tracker.crossings();
}

TEST(Traversal, ACrossingIsInterpolatedAndConfirmedOnTheFarSide) {
  // The camera walks from y = 1.5 to 2.5 in 0.1 m steps, from y = 1.95 to 2.05 across the wall.
  std::vector<double> ys;
  for (double y = 1.55; y < 2.5; y += 0.1) ys.push_back(y);
  const auto crossings = crossingsAlong(ys);
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_NEAR(crossings[0].point.y(), 2.0, 1e-9);
  EXPECT_NEAR(crossings[0].point.x(), 0.5, 1e-9);
  EXPECT_EQ(crossings[0].keyframe, 5u);  // y = 2.05, the first keyframe beyond the wall
}

TEST(Traversal, ANoisyPoseAcrossAndBackIsNoCrossing) {
  EXPECT_TRUE(crossingsAlong({1.6, 1.7, 1.8, 2.1, 1.8, 1.7, 1.6}).empty());
  // Two keyframes across are still within the window of three.
  EXPECT_TRUE(crossingsAlong({1.6, 1.7, 1.8, 2.1, 2.1, 1.8, 1.7}).empty());
}

TEST(Traversal, TooFewKeyframesOnTheFarSideIsNoCrossingYet) {
  EXPECT_TRUE(crossingsAlong({1.7, 1.8, 1.9, 2.1, 2.2}).empty());
  EXPECT_EQ(crossingsAlong({1.7, 1.8, 1.9, 2.1, 2.2, 2.3}).size(), 1u);
}

TEST(Traversal, ASignChangeFarFromThePlaneIsNoCrossing) {
  // |s| beyond d_max (1 m) on one side: the camera went round the wall, not through it.
  EXPECT_TRUE(crossingsAlong({0.2, 0.5, 0.8, 3.2, 3.3, 3.4}).empty());
}

TEST(Traversal, MergedWallsKeepTheirCrossings) {
  TraversalTracker tracker(PassageOptions{});
  for (std::size_t k = 0; k < 8; ++k)
    tracker.observe(7, kWallPlane, {0, 1.65 + 0.1 * static_cast<double>(k), 1.4}, k);
  ASSERT_EQ(tracker.crossings().size(), 1u);
  tracker.mergeWall(7, 3);
  EXPECT_EQ(tracker.crossings()[0].wall, 3);
}

// ---- Strategy II: an analytic scene --------------------------------------------------------
// The wall y = 2 (zero thickness, 2.7 m high, x in [-2.5, 2.5]) with a doorway x in [0.2, 1.1],
// z in [0, 2.0] and a glass window x in [-1.8, -1.2], z in [1.0, 1.8] (no depth return); a
// cabinet x in [-1.0, -0.3], y in [1.5, 1.95], z in [0, 1.9] stands in front of it; the floor is
// z = 0 and a back wall stands at y = 4.

struct Box3 {
  Eigen::Vector3d lo, hi;
};

std::optional<double> hitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box3& b) {
  double t0 = 0, t1 = 1e9;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (o[i] < b.lo[i] || o[i] > b.hi[i]) return std::nullopt;
      continue;
    }
    double a = (b.lo[i] - o[i]) / d[i], c = (b.hi[i] - o[i]) / d[i];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a), t1 = std::min(t1, c);
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

// Depth (camera z) of the first surface along the ray o + t d, 0 for glass or nothing.
double traceDepth(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = 1e9;
  bool glass = false;
  auto consider = [&](std::optional<double> t, bool is_glass = false) {
    if (t && *t > 1e-6 && *t < best) best = *t, glass = is_glass;
  };
  consider(hitBox(o, d, {{-1.0, 1.5, 0.0}, {-0.3, 1.95, 1.9}}));  // cabinet
  if (std::abs(d.y()) > 1e-12) {
    const double t = (2.0 - o.y()) / d.y();
    const Eigen::Vector3d p = o + t * d;
    const bool in_wall = p.x() >= -2.5 && p.x() <= 2.5 && p.z() >= 0 && p.z() <= 2.7;
    const bool doorway = p.x() > 0.2 && p.x() < 1.1 && p.z() < 2.0;
    const bool window = p.x() > -1.8 && p.x() < -1.2 && p.z() > 1.0 && p.z() < 1.8;
    if (in_wall && !doorway) consider(t, window);
    consider((4.0 - o.y()) / d.y());  // back wall
  }
  if (d.z() < 0) consider(-o.z() / d.z());  // floor
  return best < 1e8 && !glass ? best : 0.0;
}

const CameraIntrinsics kCamera{320, 240, 262.5, 262.5, 159.5, 119.5, 1000.0};

// A camera at `position` looking along +y (camera x = world x, camera y = world -z).
Pose lookingNorth(const Eigen::Vector3d& position) {
  Pose T = Pose::Identity();
  T.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  T.translation() = position;
  return T;
}

cv::Mat renderDepth(const Pose& T_world_cam) {
  cv::Mat depth(kCamera.height, kCamera.width, CV_32F);
  for (int y = 0; y < depth.rows; ++y) {
    for (int x = 0; x < depth.cols; ++x) {
      const Eigen::Vector3d ray =
          T_world_cam.linear() *
          Eigen::Vector3d((x - kCamera.cx) / kCamera.fx, (y - kCamera.cy) / kCamera.fy, 1.0);
      depth.at<float>(y, x) = static_cast<float>(traceDepth(T_world_cam.translation(), ray));
    }
  }
  return depth;
}

TEST(WallEvidence, RaysSortSolidSeeThroughOccludedAndDark) {
  WallEvidence ev(kWallPlane, Eigen::Vector3d::UnitX(), kUp, 0.05);
  std::vector<RayTarget> targets{{&ev, 0.0, {-2.6, 2.6, -0.05, 2.75, false}, 0.0}};
  const Pose T = lookingNorth({0.0, -1.5, 1.4});
  ASSERT_GT(castRays(renderDepth(T), kCamera, T, targets, PassageOptions{}), 3000u);
  auto cell = [&](double x, double z) {
    const CellEvidence* c = ev.find(ev.index(x), ev.index(z));
    return c ? *c : CellEvidence{};
  };
  EXPECT_GT(cell(1.5, 1.0).solid, 0);  // plain wall
  EXPECT_EQ(cell(1.5, 1.0).see_through, 0);
  EXPECT_GT(cell(0.65, 1.0).see_through, 0);  // the doorway
  EXPECT_EQ(cell(0.65, 1.0).solid, 0);
  EXPECT_GT(cell(0.65, 0.05).see_through, 0);  // its bottom: the floor just behind the wall
  EXPECT_GT(cell(-0.6, 1.0).occluded, 0);      // behind the cabinet
  EXPECT_EQ(cell(-0.6, 1.0).solid, 0);
  EXPECT_GT(cell(-1.5, 1.4).dark, 0);  // the glass
}

TEST(WallEvidence, NoDepthAtGrazingIncidenceIsNoDarkEvidence) {
  // A depth image with no returns at all. Seen head-on, the wall's cells are dark (glass, or
  // out of range); seen along the wall from 0.5 m off it, rays meet the wall plane within 20
  // degrees of grazing beyond about 1.4 m, where sensors return nothing from solid wall either.
  const cv::Mat nothing = cv::Mat::zeros(kCamera.height, kCamera.width, CV_32F);
  auto darkCells = [&](const Pose& T, double x0, double x1, const PassageOptions& options = {}) {
    WallEvidence ev(kWallPlane, Eigen::Vector3d::UnitX(), kUp, 0.05);
    std::vector<RayTarget> targets{{&ev, 0.0, {-5.0, 5.0, -0.05, 2.75, false}, 0.0}};
    castRays(nothing, kCamera, T, targets, options);
    int n = 0;
    for (double x = x0; x < x1; x += 0.05) {
      for (double z = 0.0; z < 2.7; z += 0.05) {
        const CellEvidence* c = ev.find(ev.index(x + 0.025), ev.index(z + 0.025));
        n += c && c->dark > 0;
      }
    }
    return n;
  };
  EXPECT_GT(darkCells(lookingNorth({0.0, -1.5, 1.4}), -1.0, 1.0), 100);
  Pose east = Pose::Identity();
  east.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera z = world x, camera x = world -y
  east.translation() = Eigen::Vector3d(0.0, 1.5, 1.4);
  EXPECT_EQ(darkCells(east, 1.6, 3.9), 0);
  PassageOptions any_angle;
  any_angle.dark_max_incidence_deg = 90;
  EXPECT_GT(darkCells(east, 1.6, 3.9, any_angle), 100);  // the rule is what keeps them out
}

TEST(Openings, DoorwayIsAPassageCabinetIsNotWindowIsAWindow) {
  WallEvidence ev(kWallPlane, Eigen::Vector3d::UnitX(), kUp, 0.05);
  std::vector<RayTarget> targets{{&ev, 0.0, {-2.6, 2.6, -0.05, 2.75, false}, 0.0}};
  for (double x : {-0.5, 0.0, 0.5}) {
    const Pose T = lookingNorth({x, -1.5, 1.4});
    castRays(renderDepth(T), kCamera, T, targets, PassageOptions{});
  }
  const auto openings = findOpenings(ev, {-2.5, 2.5, 0.0, 2.7, false}, 0.0, PassageOptions{});
  const Opening* passage = nullptr;
  const Opening* window = nullptr;
  for (const auto& o : openings) {
    if (o.verdict == OpeningVerdict::kPassage) {
      EXPECT_EQ(passage, nullptr) << "one passage only";
      passage = &o;
    }
    if (o.verdict == OpeningVerdict::kWindow) window = &o;
  }
  ASSERT_NE(passage, nullptr);
  EXPECT_NEAR(passage->extent.u_min, 0.2, 0.06);
  EXPECT_NEAR(passage->extent.u_max, 1.1, 0.06);
  EXPECT_NEAR(passage->extent.v_min, 0.0, 0.06);
  EXPECT_NEAR(passage->extent.v_max, 2.0, 0.06);
  EXPECT_EQ(passage->top, TopShape::kFlat);
  ASSERT_NE(window, nullptr);
  EXPECT_NEAR((window->extent.u_min + window->extent.u_max) / 2, -1.5, 0.06);
  EXPECT_NEAR(window->extent.v_min, 1.0, 0.06);
  EXPECT_NEAR(window->extent.v_max, 1.8, 0.06);
}

TEST(Openings, AnOpeningTooLowButBorderedByTheUnknownIsDeferred) {
  // See-through cells 0.9 m wide and 1.0 m tall at the floor, above them nothing observed.
  WallEvidence ev(kWallPlane, Eigen::Vector3d::UnitX(), kUp, 0.05);
  for (double u = -2.0; u < 2.0; u += 0.05) {
    for (double v = 0.0; v < 1.0; v += 0.05) {
      const bool inside = u > 0.2 && u < 1.1;
      for (int k = 0; k < 4; ++k)
        ev.add(u + 0.025, v + 0.025, inside ? RayOutcome::kSeeThrough : RayOutcome::kSolid);
    }
  }
  const auto openings = findOpenings(ev, {-2.0, 2.0, 0.0, 2.7, false}, 0.0, PassageOptions{});
  ASSERT_EQ(openings.size(), 1u);
  EXPECT_EQ(openings[0].verdict, OpeningVerdict::kDeferred);
  EXPECT_GT(openings[0].unknown_border, 0.3);
}

// The upper part of a doorway whose foot nobody saw (the demo's false window "n0": the camera
// walked through it, and no ray reached its lower half): see-through cells x in [0.2, 1.1],
// z in [0.55, 2.0], unobserved below, solid wall around. It was judged a window (bottom 0.55 m
// above the floor, wall above it); a window needs wall seen below it too. With its sill seen
// solid, the same cells are a window.
TEST(Openings, AnOpeningWithNoWallSeenBelowItIsNoWindow) {
  auto evidence = [](bool sill_seen) {
    WallEvidence ev(kWallPlane, Eigen::Vector3d::UnitX(), kUp, 0.05);
    for (double u = -2.0; u < 2.0; u += 0.05) {
      for (double v = 0.0; v < 2.7; v += 0.05) {
        const bool gap = u > 0.2 && u < 1.1 && v < 2.0;
        if (gap && v < 0.55 && !sill_seen) continue;  // never observed
        const RayOutcome outcome = gap && v >= 0.55 ? RayOutcome::kSeeThrough : RayOutcome::kSolid;
        for (int k = 0; k < 4; ++k) ev.add(u + 0.025, v + 0.025, outcome);
      }
    }
    return ev;
  };
  const auto doorway =
      findOpenings(evidence(false), {-2.0, 2.0, 0.0, 2.7, false}, 0.0, PassageOptions{});
  ASSERT_EQ(doorway.size(), 1u);
  EXPECT_NE(doorway[0].verdict, OpeningVerdict::kWindow);
  EXPECT_EQ(doorway[0].sill, 0.0);
  const auto window =
      findOpenings(evidence(true), {-2.0, 2.0, 0.0, 2.7, false}, 0.0, PassageOptions{});
  ASSERT_EQ(window.size(), 1u);
  EXPECT_EQ(window[0].verdict, OpeningVerdict::kWindow);
  EXPECT_EQ(window[0].sill, 1.0);
}

// A doorway x in [0.2, 1.1], z in [0, 2.0] onto a room deeper than the sensor's range: its rays
// show the far floor up to `foot` and return nothing above; the wall around it is solid.
WallEvidence doorwayPastTheRange(double foot, bool floor_seen) {
  WallEvidence ev(kWallPlane, Eigen::Vector3d::UnitX(), kUp, 0.05);
  for (double u = -2.0; u < 2.0; u += 0.05) {
    for (double v = 0.0; v < 2.7; v += 0.05) {
      RayOutcome outcome = RayOutcome::kSolid;
      if (u > 0.2 && u < 1.1 && v < 2.0)
        outcome = v < foot && floor_seen ? RayOutcome::kSeeThrough : RayOutcome::kDark;
      for (int k = 0; k < 4; ++k) ev.add(u + 0.025, v + 0.025, outcome);
    }
  }
  return ev;
}

TEST(Openings, ADoorwayWhoseUpperPartIsDarkTakesItsHeightFromTheDarkCells) {
  const auto openings = findOpenings(doorwayPastTheRange(0.7, true), {-2.0, 2.0, 0.0, 2.7, false},
                                     0.0, PassageOptions{});
  ASSERT_EQ(openings.size(), 1u);
  EXPECT_EQ(openings[0].verdict, OpeningVerdict::kPassage);
  EXPECT_NEAR(openings[0].extent.u_min, 0.2, 0.06);
  EXPECT_NEAR(openings[0].extent.u_max, 1.1, 0.06);
  EXPECT_NEAR(openings[0].extent.v_min, 0.0, 1e-9);
  EXPECT_NEAR(openings[0].extent.v_max, 2.0, 0.06);
}

// An opening x in [0.2, 1.6] whose top is `top(x)`: see-through below it, solid above (rays
// ended on the lintel or the arch's underside) up to `seen_above` over the top, unobserved
// higher; `hidden(x, z)` cells were occluded instead.
WallEvidence openingWithTop(
    const std::function<double(double)>& top,
    const std::function<bool(double, double)>& hidden = [](double, double) { return false; },
    double seen_above = 10.0) {
  WallEvidence ev(kWallPlane, Eigen::Vector3d::UnitX(), kUp, 0.05);
  for (double u = -1.0; u < 2.8; u += 0.05) {
    for (double v = 0.0; v < 2.7; v += 0.05) {
      const double x = u + 0.025, z = v + 0.025;
      if (x > 0.2 && x < 1.6 && z > top(x) + seen_above) continue;  // never observed
      RayOutcome outcome =
          x > 0.2 && x < 1.6 && z < top(x) ? RayOutcome::kSeeThrough : RayOutcome::kSolid;
      if (hidden(x, z)) outcome = RayOutcome::kOccluded;
      for (int k = 0; k < 4; ++k) ev.add(x, z, outcome);
    }
  }
  return ev;
}

// The (last) opening judged a passage, by value: callers pass findOpenings' result straight in.
std::optional<Opening> thePassage(const std::vector<Opening>& openings) {
  std::optional<Opening> found;
  for (const auto& o : openings) {
    if (o.verdict == OpeningVerdict::kPassage) found = o;
  }
  return found;
}

TEST(Openings, RaysStoppedInFrontOfTheWallDoNotOutvoteTheDirectOnes) {
  // The doorway x in [0.2, 1.1], z in [0, 2.0], seen through directly by 4 rays per cell, and
  // "hidden" by 10 rays per cell from the next room, which ended on the wall between (the same
  // cells, from cameras that could not see them). The direct rays decide: still a passage.
  WallEvidence ev(kWallPlane, Eigen::Vector3d::UnitX(), kUp, 0.05);
  for (double u = -2.0; u < 2.0; u += 0.05) {
    for (double v = 0.0; v < 2.7; v += 0.05) {
      const bool doorway = u > 0.2 && u < 1.1 && v < 2.0;
      for (int k = 0; k < 4; ++k)
        ev.add(u + 0.025, v + 0.025, doorway ? RayOutcome::kSeeThrough : RayOutcome::kSolid);
      for (int k = 0; k < 10; ++k) ev.add(u + 0.025, v + 0.025, RayOutcome::kOccluded);
    }
  }
  const auto p = thePassage(findOpenings(ev, {-2.0, 2.0, 0.0, 2.7, false}, 0.0, PassageOptions{}));
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->extent.u_min, 0.2, 0.06);
  EXPECT_NEAR(p->extent.u_max, 1.1, 0.06);
  EXPECT_NEAR(p->extent.v_max, 2.0, 0.06);
  EXPECT_EQ(p->top, TopShape::kFlat);
}

TEST(Openings, AnArchedTopIsAnArchwayAFlatOneIsNot) {
  // Spring at 1.9 m, apex 2.4 m over the 1.4 m span (the simulator's archways).
  const auto arch = [](double x) {
    const double t = (x - 0.9) / 0.7;
    return 1.9 + 0.5 * std::sqrt(std::max(0.0, 1 - t * t));
  };
  const auto openings =
      findOpenings(openingWithTop(arch), {-1.0, 2.8, 0.0, 2.7, false}, 0.0, PassageOptions{});
  const auto a = thePassage(openings);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->top, TopShape::kArched);
  const auto flat = thePassage(findOpenings(openingWithTop([](double) { return 2.1; }),
                                            {-1.0, 2.8, 0.0, 2.7, false}, 0.0, PassageOptions{}));
  ASSERT_TRUE(flat.has_value());
  EXPECT_EQ(flat->top, TopShape::kFlat);
  // Seen from below, only the arch's underside (one row of wall) above the opening: still one.
  const auto thin = thePassage(findOpenings(openingWithTop(
                                                arch, [](double, double) { return false; }, 0.05),
                                            {-1.0, 2.8, 0.0, 2.7, false}, 0.0, PassageOptions{}));
  ASSERT_TRUE(thin.has_value());
  EXPECT_EQ(thin->top, TopShape::kArched);
}

TEST(Openings, AHiddenCornerLeavesADoorwayFlatAHiddenTopLeavesItUnseen) {
  // A flat 2.1 m doorway; something in front hid its upper left corner (x < 0.6, z > 1.6): the
  // corner's open cells end lower, but the solid top above them is still the lintel.
  const auto hidden = [](double x, double z) { return x < 0.6 && z > 1.6 && z < 2.15; };
  const auto d = thePassage(findOpenings(openingWithTop([](double) { return 2.1; }, hidden),
                                         {-1.0, 2.8, 0.0, 2.7, false}, 0.0, PassageOptions{}));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->top, TopShape::kFlat);
  // Its whole top hidden (seen only from the next room, through another wall): not known.
  const auto top_hidden = [](double, double z) { return z > 1.9 && z < 2.3; };
  const auto u = thePassage(findOpenings(openingWithTop([](double) { return 2.1; }, top_hidden),
                                         {-1.0, 2.8, 0.0, 2.7, false}, 0.0, PassageOptions{}));
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->top, TopShape::kUnseen);
}

TEST(Openings, ADarkGapThatNeverShowedTheFloorIsNoPassage) {
  // The same gap all dark (glass to the floor, or nothing seen through it): not open.
  for (const auto& o : findOpenings(doorwayPastTheRange(0.7, false), {-2.0, 2.0, 0.0, 2.7, false},
                                    0.0, PassageOptions{})) {
    EXPECT_NE(o.verdict, OpeningVerdict::kPassage);
  }
}
// ---- Fusion --------------------------------------------------------------------------------

perception::PlaneSegment wallSegment() {
  perception::PlaneSegment s;
  s.cls = SemanticClass::kWall;
  for (double x = -2.5; x <= 2.5; x += 0.04) {
    for (double z = 0.0; z <= 2.7; z += 0.04) {
      if (x > 0.2 && x < 1.1 && z < 2.0) continue;
      s.points.push_back(Eigen::Vector3f(static_cast<float>(x), 2.0f, static_cast<float>(z)));
    }
  }
  s.plane = Plane{Eigen::Vector3d(0, -1, 0), 2.0};
  s.centroid = Eigen::Vector3d(0, 2, 1.35);
  return s;
}

// The camera looks at the wall from three places in front of the window, then walks north
// along x (through the doorway's middle for x = 0.65), 0.2 m per keyframe; the map sees the wall
// until the camera reaches it.
// With `closed_door`, the map also sees a closed door x in [1.4, 2.2], z in [0, 2.0] in the wall
// (the depth images show it as wall: a closed door is as solid to the rays).
perception::PlaneSegment closedDoorSegment() {
  perception::PlaneSegment s;
  s.cls = SemanticClass::kDoor;
  for (double x = 1.42; x <= 2.18; x += 0.04) {
    for (double z = 0.02; z <= 2.0; z += 0.04)
      s.points.push_back(Eigen::Vector3f(static_cast<float>(x), 2.0f, static_cast<float>(z)));
  }
  s.plane = Plane{Eigen::Vector3d(0, -1, 0), 2.0};
  s.centroid = Eigen::Vector3d(1.8, 2, 1.0);
  return s;
}

// An open leaf hinged on the doorway's west jamb (x = 0.2), swung 90 degrees to the north and
// seen in part: only y in [2.35, 2.9] (of 2.0 to 2.9) and z in [0.8, 2.0] (of 0 to 2.0), as a
// camera close to it sees a leaf whose lower part furniture hides.
perception::PlaneSegment partlySeenOpenLeaf() {
  perception::PlaneSegment s;
  s.cls = SemanticClass::kDoor;
  for (double y = 2.37; y <= 2.89; y += 0.04) {
    for (double z = 0.82; z <= 1.99; z += 0.04)
      s.points.push_back(Eigen::Vector3f(0.2f, static_cast<float>(y), static_cast<float>(z)));
  }
  s.plane = Plane{Eigen::Vector3d(1, 0, 0), -0.2};
  s.centroid = Eigen::Vector3d(0.2, 2.63, 1.4);
  return s;
}

void walkThroughTheDoorway(mapping::StructuralMap& map, PassageDetector& detector, double x = 0.65,
                           const std::vector<perception::PlaneSegment>& doors = {},
                           const Eigen::Vector3d& first_up = kUp) {
  std::vector<Eigen::Vector3d> path{{-1.0, -1.5, 1.4}, {-0.6, -1.5, 1.4}, {-0.2, -1.5, 1.4}};
  for (double y = -1.5; y <= 3.5; y += 0.2) path.emplace_back(x, y, 1.4);
  for (std::size_t kf = 0; kf < path.size(); ++kf) {
    const Pose T = lookingNorth(path[kf]);
    std::vector<perception::PlaneSegment> seen{wallSegment()};
    seen.insert(seen.end(), doors.begin(), doors.end());
    if (path[kf].y() < 1.8) map.integrate(seen, kf, T.translation(), kf == 0 ? first_up : kUp);
    Frame frame;
    frame.depth = renderDepth(T);
    detector.addKeyframe(kf, frame, T, map);
  }
}

TEST(PassageDetector, AWalkThroughTheDoorwayFusesTraversalAndOpening) {
  mapping::StructuralMap map{mapping::MappingOptions{}};
  PassageDetector detector(kCamera, PassageOptions{});
  walkThroughTheDoorway(map, detector);
  const auto passages = detector.passages(map);
  ASSERT_EQ(passages.size(), 1u);
  const Passage& p = passages[0];
  EXPECT_EQ(p.traversals, 1);
  EXPECT_TRUE(p.opening);
  EXPECT_TRUE(p.traversable);
  EXPECT_EQ(p.kind, PassageKind::kDoorway);
  EXPECT_EQ(p.door, -1);
  EXPECT_NEAR(p.centroid.x(), 0.65, 0.05);
  EXPECT_NEAR(p.centroid.y(), 2.0, 0.02);
  EXPECT_NEAR(p.width, 0.9, 0.1);
  EXPECT_GT(p.confidence, 0.7);
  const auto windows = detector.windows(map);
  ASSERT_EQ(windows.size(), 1u);
  EXPECT_NEAR(windows[0].centroid.x(), -1.5, 0.06);
  EXPECT_NEAR(windows[0].centroid.z(), 1.4, 0.06);
}

TEST(PassageDetector, ACrossingWhereTheRaysSawSolidWallIsNoPassage) {
  // The poses walk through solid wall at x = 1.8 (a bad pose, or a misfitted plane): the
  // crossing is confirmed, but the rays saw wall there, so only the doorway (from its opening)
  // remains, without traversals.
  mapping::StructuralMap map{mapping::MappingOptions{}};
  PassageDetector detector(kCamera, PassageOptions{});
  walkThroughTheDoorway(map, detector, 1.8);
  const auto passages = detector.passages(map);
  ASSERT_EQ(passages.size(), 1u);
  EXPECT_EQ(passages[0].traversals, 0);
  EXPECT_TRUE(passages[0].opening);
  EXPECT_NEAR(passages[0].centroid.x(), 0.65, 0.05);
}

TEST(PassageDetector, ACrossingThroughAClosedDoorIsKeptDespiteTheSolidRays) {
  // The same walk at x = 1.8, but a closed door stands there: the camera opened it and went
  // through (the depth images still show it shut). The door's doorway takes the crossing and is
  // traversable; the opening's doorway stays as it is.
  mapping::StructuralMap map{mapping::MappingOptions{}};
  PassageDetector detector(kCamera, PassageOptions{});
  walkThroughTheDoorway(map, detector, 1.8, {closedDoorSegment()});
  ASSERT_EQ(map.reportedDoors().size(), 1u);
  ASSERT_TRUE(map.reportedDoors()[0]->closed());
  const auto passages = detector.passages(map);
  ASSERT_EQ(passages.size(), 2u);
  const Passage& door = passages[0].door >= 0 ? passages[0] : passages[1];
  const Passage& opening = passages[0].door >= 0 ? passages[1] : passages[0];
  EXPECT_EQ(door.traversals, 1);
  EXPECT_TRUE(door.traversable);
  EXPECT_NEAR(door.centroid.x(), 1.8, 0.06);
  EXPECT_NEAR(door.width, 0.8, 0.1);
  EXPECT_EQ(opening.traversals, 0);
  EXPECT_TRUE(opening.opening);
  EXPECT_NEAR(opening.centroid.x(), 0.65, 0.05);
}

// Issue 11: a passage through an open door took its width and height from the part of the leaf
// that was seen (0.55 x 1.2 m here), though the rays saw the doorway around it whole (0.9 x
// 2.0 m). The leaf hangs on the jamb, stands on the floor, and fills the opening it swung from.
TEST(PassageDetector, AnOpenDoorSeenInPartTakesTheExtentOfItsOpening) {
  mapping::StructuralMap map{mapping::MappingOptions{}};
  PassageDetector detector(kCamera, PassageOptions{});
  walkThroughTheDoorway(map, detector, 0.65, {partlySeenOpenLeaf()});
  ASSERT_EQ(map.reportedDoors().size(), 1u);
  ASSERT_FALSE(map.reportedDoors()[0]->closed());
  const auto passages = detector.passages(map);
  ASSERT_EQ(passages.size(), 1u);
  const Passage& p = passages[0];
  EXPECT_GE(p.door, 0);
  EXPECT_TRUE(p.opening);
  EXPECT_EQ(p.traversals, 1);
  EXPECT_NEAR(p.width, 0.9, 0.1);
  EXPECT_NEAR(p.height, 2.0, 0.1);
  EXPECT_NEAR(p.centroid.x(), 0.65, 0.05);
  const auto doors = detector.doorExtents(map);
  ASSERT_EQ(doors.size(), 1u);
  const DoorExtent& d = doors[0];
  EXPECT_TRUE(d.hinge_on_wall);
  EXPECT_NEAR(d.hinge.x(), 0.2, 0.03);  // on the jamb, in the wall's plane (no thickness here)
  EXPECT_NEAR(d.hinge.y(), 2.0, 0.03);
  EXPECT_NEAR(d.width, 0.9, 0.1);
  EXPECT_NEAR(d.height, 2.0, 0.1);
  EXPECT_NEAR(d.centroid.y(), 2.45, 0.06);  // the leaf's middle, from the hinge to its free edge
  EXPECT_NEAR(d.centroid.z(), 1.0, 0.06);
}

// Up from the camera alone was 10 degrees off in the first keyframe (before the ground was seen):
// the wall, made then, turns upright when up is known, and its ray evidence must follow it, or
// every cell lands up to v sin(10 deg) off the wall (apartment seed 301: its passages drawn
// 0.2 m beside their wall).
TEST(PassageDetector, EvidenceFollowsItsWallToANewUp) {
  mapping::StructuralMap map{mapping::MappingOptions{}};
  PassageDetector detector(kCamera, PassageOptions{});
  walkThroughTheDoorway(map, detector, 0.65, {},
                        Eigen::AngleAxisd(degToRad(10.0), Eigen::Vector3d::UnitX()) * kUp);
  const auto passages = detector.passages(map);
  ASSERT_EQ(passages.size(), 1u);
  EXPECT_TRUE(passages[0].opening);
  EXPECT_NEAR(passages[0].centroid.x(), 0.65, 0.05);
  EXPECT_NEAR(passages[0].centroid.y(), 2.0, 0.03);
  EXPECT_NEAR(passages[0].centroid.z(), 1.0, 0.1);
  EXPECT_NEAR(passages[0].width, 0.9, 0.1);
  ASSERT_EQ(detector.windows(map).size(), 1u);
  EXPECT_NEAR(detector.windows(map)[0].centroid.y(), 2.0, 0.03);
}

TEST(PassageDetector, WhereTheCameraWentThroughTheWallThereIsNoWindow) {
  // The poses walk through the window at x = -1.5 (its glass returns no depth, so the rays do
  // not contradict the crossing): there is a passage, and the window is its upper part, no
  // window. (A real walk through a doorway whose foot the rays never saw looks the same.)
  mapping::StructuralMap map{mapping::MappingOptions{}};
  PassageDetector detector(kCamera, PassageOptions{});
  walkThroughTheDoorway(map, detector, -1.5);
  const auto passages = detector.passages(map);
  EXPECT_TRUE(std::any_of(passages.begin(), passages.end(), [](const Passage& p) {
    return p.traversals > 0 && std::abs(p.centroid.x() + 1.5) < 0.1;
  }));
  EXPECT_TRUE(detector.windows(map).empty());
}

TEST(PassageDetector, TraversalsAloneGiveAnUnknownPassageOfDefaultSize) {
  mapping::StructuralMap map{mapping::MappingOptions{}};
  PassageStrategies only_traversals;
  only_traversals.openings = false;
  PassageDetector detector(kCamera, PassageOptions{}, only_traversals);
  walkThroughTheDoorway(map, detector);
  const auto passages = detector.passages(map);
  ASSERT_EQ(passages.size(), 1u);
  EXPECT_EQ(passages[0].kind, PassageKind::kUnknown);
  EXPECT_FALSE(passages[0].opening);
  EXPECT_NEAR(passages[0].width, 1.5, 1e-9);
  EXPECT_NEAR(passages[0].height, 2.0, 1e-9);
  EXPECT_NEAR(passages[0].centroid.x(), 0.65, 0.01);
  EXPECT_TRUE(detector.windows(map).empty());
}

}  // namespace
}  // namespace lintel::passages
