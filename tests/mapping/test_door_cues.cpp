// Doors on the geometric path: a wall at y = 0 (normal +y) seen from y = 3.5, rendered exactly
// (no noise) with a leaf, a panel or a casing in it, so the cues' answers are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <optional>

#include "lintel/core/angles.hpp"
#include "lintel/core/error.hpp"
#include "lintel/core/vocabulary.hpp"
#include "lintel/mapping/door_cues.hpp"
#include "lintel/mapping/mapper.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "plane_patches.hpp"

namespace lintel::mapping {
namespace {

// A box-shaped relief in the wall: x in [x0, x1], z in [z0, z1], its surface at y = depth
// (negative: recessed behind the face y = 0; positive: proud of it), in colour bgr.
struct Relief {
  double x0, x1, z0, z1, depth;
  cv::Vec3b bgr;
};

const cv::Vec3b kWallColour{175, 190, 200};

CameraIntrinsics camera() {
  CameraIntrinsics k;
  k.width = 640, k.height = 480, k.fx = k.fy = 525, k.cx = 319.5, k.cy = 239.5;
  return k;
}

// Looking along -y at the wall from (x, y, 1.4), upright.
Pose viewFrom(double x, double y = 3.5) {
  Pose T = Pose::Identity();
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(-1, 0, 0);  // right
  R.col(1) = Eigen::Vector3d(0, 0, -1);  // down
  R.col(2) = Eigen::Vector3d(0, -1, 0);  // forward
  T.linear() = R;
  T.translation() = Eigen::Vector3d(x, y, 1.4);
  return T;
}

// Depth and colour of the wall, the floor (z = 0, grey) and the reliefs; the first relief whose
// face the ray meets inside its rectangle wins (reliefs do not overlap in these tests, except
// a casing around a leaf, listed after it).
Frame render(const Pose& T, const std::vector<Relief>& reliefs) {
  const CameraIntrinsics k = camera();
  Frame f;
  f.depth = cv::Mat(k.height, k.width, CV_32FC1, cv::Scalar(0));
  f.rgb = cv::Mat(k.height, k.width, CV_8UC3, cv::Scalar(0, 0, 0));
  const Eigen::Vector3d o = T.translation();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d d =
          T.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1);
      double best = std::numeric_limits<double>::infinity();
      cv::Vec3b colour;
      const auto hitPlaneY = [&](double y, const cv::Vec3b& c, const Relief* r) {
        const double t = (y - o.y()) / d.y();
        if (!(t > 0) || t >= best) return;
        const Eigen::Vector3d p = o + t * d;
        if (r && (p.x() < r->x0 || p.x() > r->x1 || p.z() < r->z0 || p.z() > r->z1)) return;
        if (!r && p.z() < 0) return;
        best = t, colour = c;
      };
      for (const Relief& r : reliefs) {
        if (r.depth > 0) hitPlaneY(r.depth, r.bgr, &r);
      }
      if (!std::isfinite(best)) {
        // The face, unless a recessed relief opens behind it.
        const double t = (0 - o.y()) / d.y();
        const Eigen::Vector3d p = o + t * d;
        const Relief* hole = nullptr;
        for (const Relief& r : reliefs) {
          if (r.depth < 0 && p.x() >= r.x0 && p.x() <= r.x1 && p.z() >= r.z0 && p.z() <= r.z1)
            hole = &r;
        }
        hole ? hitPlaneY(hole->depth, hole->bgr, hole) : hitPlaneY(0, kWallColour, nullptr);
      }
      if (d.z() < 0) {
        const double t = -o.z() / d.z();
        if (t < best) best = t, colour = cv::Vec3b(128, 128, 128);
      }
      if (std::isfinite(best)) f.depth.at<float>(v, u) = static_cast<float>(best);
      f.rgb.at<cv::Vec3b>(v, u) = colour;
    }
  }
  return f;
}

perception::PlaneSegment floorPatch() {
  perception::PlaneSegment s;
  s.cls = SemanticClass::kFloor;
  for (double x = -3; x <= 3; x += 0.05)
    for (double y = 0.05; y <= 3; y += 0.05) s.points.emplace_back(x, y, 0);
  s.plane = Plane{Eigen::Vector3d::UnitZ(), 0};
  s.centroid = Eigen::Vector3d(0, 1.5, 0);
  return s;
}

// A map with the wall (6 m along x, 2.7 m high) and the floor, seen in three keyframes.
StructuralMap mapWithWall(const MappingOptions& o) {
  StructuralMap map(o);
  const auto wall = test::verticalPatch(SemanticClass::kWall, Eigen::Vector3d(-3, 0, 0),
                                        Eigen::Vector3d::UnitX(), 6, 0, 2.7);
  for (std::size_t kf = 0; kf < 3; ++kf)
    map.integrate({wall, floorPatch()}, kf, viewFrom(0).translation(), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(map.reportedWalls().size(), 1u);
  return map;
}

const Relief kLeaf{-0.45, 0.45, 0.0, 2.0, -0.04, cv::Vec3b(40, 60, 95)};  // dark wood, 4 cm in
const Relief kWallPaintLeaf{-0.45, 0.45, 0.0, 2.0, -0.04, kWallColour};
const Relief kFlushLeaf{-0.45, 0.45, 0.0, 2.0, -0.002, cv::Vec3b(40, 60, 95)};
const Relief kFlushWallPaintLeaf{-0.45, 0.45, 0.0, 2.0, -0.002, kWallColour};
// A casing 7 cm wide and 1.5 cm proud: the jambs and the head around the leaf.
const Relief kLeftJamb{-0.52, -0.45, 0.0, 2.07, 0.015, cv::Vec3b(235, 240, 240)};
const Relief kRightJamb{0.45, 0.52, 0.0, 2.07, 0.015, cv::Vec3b(235, 240, 240)};
const Relief kHead{-0.52, 0.52, 2.0, 2.07, 0.015, cv::Vec3b(235, 240, 240)};

std::vector<DoorLeafObservation> cuesOf(const std::vector<Relief>& reliefs,
                                        const std::string& mode = "both", double x = 0) {
  MappingOptions o;
  o.door_cues = mode;
  const StructuralMap map = mapWithWall(o);
  return DoorCues(camera(), o).find(render(viewFrom(x), reliefs), viewFrom(x), map);
}

struct Box {
  double x0 = 1e9, x1 = -1e9, z0 = 1e9, z1 = -1e9;
  double y_median = 0;  ///< the depth of most cells (edge cells mix the leaf with the floor)
};

Box boxOf(const perception::PlaneSegment& s) {
  Box b;
  std::vector<double> ys;
  for (const auto& p : s.points) {
    b.x0 = std::min<double>(b.x0, p.x()), b.x1 = std::max<double>(b.x1, p.x());
    b.z0 = std::min<double>(b.z0, p.z()), b.z1 = std::max<double>(b.z1, p.z());
    ys.push_back(p.y());
  }
  std::nth_element(ys.begin(), ys.begin() + static_cast<long>(ys.size() / 2), ys.end());
  b.y_median = ys[ys.size() / 2];
  return b;
}

TEST(DoorCues, ALeafRecessedInItsWallAndStandingOnTheFloorIsFoundByDepthAndColour) {
  const auto found = cuesOf({kLeaf});
  ASSERT_EQ(found.size(), 1u);
  const Box b = boxOf(found[0].segment);
  // Cell centres of the leaf's 5 cm cells: within a cell of its sides; the top row, partly
  // hidden behind the face from below, may hold too few samples to count.
  EXPECT_NEAR(b.x0, -0.45, 0.06);
  EXPECT_NEAR(b.x1, 0.45, 0.06);
  EXPECT_LT(b.z0, 0.1);
  EXPECT_NEAR(b.z1, 2.0, 0.11);
  // Each cell at its measured depth: the leaf's face, 4 cm behind the wall's.
  EXPECT_NEAR(b.y_median, -0.04, 0.002);
  EXPECT_EQ(found[0].segment.cls, SemanticClass::kDoor);
  EXPECT_EQ(found[0].evidence, bit(DoorEvidence::kDepth) | bit(DoorEvidence::kColour));
}

TEST(DoorCues, AWallPaintedLeafIsFoundByItsRecessAlone) {
  const auto found = cuesOf({kWallPaintLeaf});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].evidence, bit(DoorEvidence::kDepth));
  EXPECT_TRUE(cuesOf({kWallPaintLeaf}, "colour").empty());
}

TEST(DoorCues, ARecessAboveTheFloorOrNarrowerThanALeafIsNoLeaf) {
  const Relief niche{-0.3, 0.3, 1.1, 1.7, -0.09, kWallColour};
  EXPECT_TRUE(cuesOf({niche}).empty());
  const Relief slot{-0.05, 0.05, 0.0, 2.0, -0.06, kWallColour};
  EXPECT_TRUE(cuesOf({slot}).empty());
  // Deeper than a leaf sits: an opening or an alcove, not a door.
  const Relief alcove{-0.45, 0.45, 0.0, 2.0, -0.3, kWallColour};
  EXPECT_TRUE(cuesOf({alcove}).empty());
}

TEST(DoorCues, AFlushLeafOfAnotherColourIsFoundByColourAndItsCasingByTheProudBands) {
  const auto by_colour = cuesOf({kFlushLeaf}, "colour");
  ASSERT_EQ(by_colour.size(), 1u);
  EXPECT_EQ(by_colour[0].evidence, bit(DoorEvidence::kColour));
  const auto cased = cuesOf({kFlushLeaf, kLeftJamb, kRightJamb, kHead});
  ASSERT_EQ(cased.size(), 1u);
  EXPECT_EQ(cased[0].evidence, bit(DoorEvidence::kColour) | bit(DoorEvidence::kCasing));
  // The casing, nearer the camera, hides the leaf's outer cells at an angle: within 1.5 cells.
  const Box b = boxOf(cased[0].segment);
  EXPECT_NEAR(b.x0, -0.45, 0.08);
  EXPECT_NEAR(b.x1, 0.45, 0.08);
}

// Three keyframes of `reliefs`, from x = -0.3, 0 and 0.3, integrated into the map of the wall
// (a cue counts for a door once two views showed it).
StructuralMap mapOfViews(const std::vector<Relief>& reliefs, const MappingOptions& o,
                         double distance = 3.5) {
  StructuralMap map = mapWithWall(o);
  const DoorCues cues(camera(), o);
  for (std::size_t kf = 3; kf < 6; ++kf) {
    const Pose T = viewFrom(0.3 * (static_cast<double>(kf) - 4), distance);
    for (const auto& leaf : cues.find(render(T, reliefs), T, map))
      map.integrateDoorObservation(leaf.segment, leaf.evidence, kf, T.translation());
  }
  return map;
}

TEST(DoorCues, WithBothCuesOnADoorNeedsTwoOfThemAndOneCueAloneIsNoDoor) {
  MappingOptions o;
  // Colour alone: a poster or a rug on the floor as much as a door.
  StructuralMap flush = mapOfViews({kFlushLeaf}, o);
  EXPECT_EQ(flush.doors().size(), 1u);
  EXPECT_TRUE(flush.reportedDoors().empty());
  // Recessed alone, wall-painted: a niche as much as a door.
  EXPECT_TRUE(mapOfViews({kWallPaintLeaf}, o).reportedDoors().empty());
  // Colour and casing.
  EXPECT_EQ(mapOfViews({kFlushLeaf, kLeftJamb, kRightJamb, kHead}, o).reportedDoors().size(), 1u);
  // The recess alone suffices when depth is the only cue asked for.
  o.door_cues = "depth";
  EXPECT_EQ(mapOfViews({kWallPaintLeaf}, o).reportedDoors().size(), 1u);
}

TEST(DoorCues, AFlushWallPaintedLeafShowsNoCue) {
  // The documented blind spot: nothing in depth or colour tells it from its wall.
  EXPECT_TRUE(cuesOf({kFlushWallPaintLeaf, kLeftJamb, kRightJamb, kHead}).empty());
}

TEST(DoorCues, DepthOnlyIgnoresColourAndOffFindsNothing) {
  EXPECT_TRUE(cuesOf({kFlushLeaf}, "depth").empty());
  EXPECT_EQ(cuesOf({kLeaf}, "depth").size(), 1u);
  EXPECT_TRUE(cuesOf({kLeaf}, "off").empty());
}

TEST(DoorCues, AHandleIsTheSecondCueOfAWallPaintedLeaf) {
  // A lever 12 cm long and 2 cm high, 7.5 cm out of the leaf, 5.5-17.5 cm from its free edge,
  // seen from 2.8 m (handles are judged within 3 m).
  const Relief lever{0.275, 0.395, 0.99, 1.01, -0.04 + 0.075, cv::Vec3b(184, 190, 190)};
  MappingOptions o;
  const StructuralMap with_handle = mapOfViews({kWallPaintLeaf, lever}, o, 2.8);
  ASSERT_EQ(with_handle.reportedDoors().size(), 1u);
  EXPECT_EQ(with_handle.reportedDoors()[0]->evidence,
            bit(DoorEvidence::kDepth) | bit(DoorEvidence::kHandle));
  EXPECT_TRUE(mapOfViews({kWallPaintLeaf}, o, 2.8).reportedDoors().empty());
  // A box standing on the floor in front of the leaf is no handle: it is not a few cm tall.
  const Relief box{0.275, 0.395, 0.0, 1.2, -0.04 + 0.075, cv::Vec3b(184, 190, 190)};
  EXPECT_TRUE(mapOfViews({kWallPaintLeaf, box}, o, 2.8).reportedDoors().empty());
}

TEST(DoorCues, ObservationsAccumulateIntoOneClosedDoorReportedWhenLeafSized) {
  const StructuralMap map = mapOfViews({kLeaf}, MappingOptions{});
  const auto doors = map.reportedDoors();
  ASSERT_EQ(doors.size(), 1u);
  const MapDoor& d = *doors[0];
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.byCues());
  EXPECT_EQ(d.evidence, bit(DoorEvidence::kDepth) | bit(DoorEvidence::kColour));
  EXPECT_EQ(d.wall, map.reportedWalls()[0]->id);
  EXPECT_NEAR(d.extent().width(), 0.9, 0.1);
  EXPECT_NEAR(d.extent().height(), 2.0, 0.1);
}

TEST(DoorCues, ACueDoorWiderThanALeafIsNotReported) {
  MappingOptions o;
  o.door_leaf_max_width = 0.8;  // the 0.9 m leaf is too wide now
  const StructuralMap map = mapOfViews({kLeaf}, o);
  EXPECT_EQ(map.doors().size(), 1u);
  EXPECT_TRUE(map.reportedDoors().empty());
}

TEST(DoorCues, OptionsOutOfRangeAreNamed) {
  MappingOptions o;
  o.door_cues = "maybe";
  EXPECT_THROW(
      {
        try {
          o.validate();
        } catch (const ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find("mapping.door_cues"), std::string::npos);
          throw;
        }
      },
      ConfigError);
  o = MappingOptions{};
  o.door_cue_min_recess = 0.2;  // above the maximum
  EXPECT_THROW(o.validate(), ConfigError);
  o = MappingOptions{};
  o.door_leaf_max_height = 1.0;  // below the minimum
  EXPECT_THROW(o.validate(), ConfigError);
  o.door_leaf_max_height = 1e300;  // a grid no keyframe could hold
  EXPECT_THROW(o.validate(), ConfigError);
}

}  // namespace
}  // namespace lintel::mapping

namespace lintel::mapping {
namespace {

// An open leaf 0.85 m wide, 2.02 m high, hinged at x = 0.5 on the wall y = 0 and swung 70
// degrees out of it towards the camera.
perception::PlaneSegment openLeaf(double width = 0.85, double top = 2.02) {
  const Eigen::Vector3d t(std::cos(degToRad(110.0)), std::sin(degToRad(110.0)), 0);
  return test::verticalPatch(SemanticClass::kWall, Eigen::Vector3d(0.5, 0.01, 0), t, width, 0.01,
                             top);
}

SemanticClass namedAs(std::vector<perception::PlaneSegment> segments, const StructuralMap& map) {
  nameOpenLeaves(segments, map, Eigen::Vector3d::UnitZ(), MappingOptions{});
  return segments[0].cls;
}

TEST(OpenLeaves, ADoorSizedPlaneHingedAtAWallAtAnAngleIsNamedDoor) {
  const StructuralMap map = mapWithWall(MappingOptions{});
  EXPECT_EQ(namedAs({openLeaf()}, map), SemanticClass::kDoor);
}

TEST(OpenLeaves, FurnitureSidesStubsAndNarrowPlanesStayWalls) {
  const StructuralMap map = mapWithWall(MappingOptions{});
  // A wardrobe's side: its front meets the far edge, parallel to the wall.
  const perception::PlaneSegment side = openLeaf();
  Eigen::Vector3d free_edge = side.centroid;
  for (const auto& p : side.points) {
    if (p.y() > free_edge.y()) free_edge = p.cast<double>();
  }
  const auto front =
      test::verticalPatch(SemanticClass::kWall, Eigen::Vector3d(free_edge.x(), free_edge.y(), 0),
                          Eigen::Vector3d::UnitX(), 1.0, 0.01, 2.02);
  EXPECT_EQ(namedAs({side, front}, map), SemanticClass::kWall);
  // A wall stub up to the ceiling, a plane narrower than a leaf.
  EXPECT_EQ(namedAs({openLeaf(0.85, 2.7)}, map), SemanticClass::kWall);
  EXPECT_EQ(namedAs({openLeaf(0.3)}, map), SemanticClass::kWall);
  // A leaf flat against its wall is no open leaf (the closed-door cues find closed leaves).
  const auto flat = test::verticalPatch(SemanticClass::kWall, Eigen::Vector3d(0.5, 0.03, 0),
                                        Eigen::Vector3d::UnitX(), 0.85, 0.01, 2.02);
  EXPECT_EQ(namedAs({flat}, map), SemanticClass::kWall);
}

TEST(OpenLeaves, AnOpenLeafIsReportedOnlyWhereRaysWentThroughTheWallBesideItsHinge) {
  MappingOptions o;
  auto build = [&](bool doorway) {
    StructuralMap map = mapWithWall(o);
    perception::PlaneSegment leaf = openLeaf();
    leaf.cls = SemanticClass::kDoor;
    // Through a doorway beside the hinge the camera sees the next room's wall, 3 m behind.
    const auto far_wall = test::verticalPatch(SemanticClass::kWall, Eigen::Vector3d(0.6, -3, 0),
                                              Eigen::Vector3d::UnitX(), 1.4, 0.3, 2.2);
    for (std::size_t kf = 3; kf < 6; ++kf) {
      std::vector<perception::PlaneSegment> seen{leaf};
      if (doorway) seen.push_back(far_wall);
      map.integrate(seen, kf, viewFrom(0).translation(), Eigen::Vector3d::UnitZ(), false);
    }
    return map;
  };
  const StructuralMap solid = build(false);
  ASSERT_EQ(solid.doors().size(), 1u);
  EXPECT_EQ(solid.doors()[0].evidence, bit(DoorEvidence::kLeaf));
  EXPECT_TRUE(solid.reportedDoors().empty());
  const StructuralMap open = build(true);
  ASSERT_EQ(open.reportedDoors().size(), 1u);
  EXPECT_FALSE(open.reportedDoors()[0]->closed());
}

}  // namespace
}  // namespace lintel::mapping
