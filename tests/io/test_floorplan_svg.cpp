#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "lintel/io/floorplan_svg.hpp"

namespace lintel::io {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

Pose cameraAt(const Vector3d& p) {
  Pose T = Pose::Identity();
  T.translation() = p;
  return T;
}

// A 6 m x 4 m room: w0 along x at y = 0 (an archway, a window, a closed door), w1 along y at
// x = 6 (a doorway whose door stands open at 90 degrees, hinged at y = 1, swung into the room).
// Plus nodes that name a wall the graph does not have.
SceneGraph smallBuilding() {
  SceneGraph g;
  g.grounds.push_back({"g0", Plane{Vector3d(0, 0, -1), 0.0}, 0.0, 24.0, 3});  // normal down
  g.walls.push_back({"w0",
                     Plane{Vector3d(0, 1, 0), 0.0},
                     {Vector3d(0, 0, 0), Vector3d(6, 0, 0)},
                     0,
                     2.5,
                     6,
                     100,
                     3});
  g.walls.push_back({"w1",
                     Plane{Vector3d(-1, 0, 0), 6.0},
                     {Vector3d(6, 0, 0), Vector3d(6, 4, 0)},
                     0,
                     2.5,
                     4,
                     80,
                     3});
  SgDoor closed;
  closed.id = "d0";
  closed.centroid = {4, 0, 1};
  closed.width = 0.9;
  closed.height = 2;
  closed.state = DoorState::kClosed;
  closed.wall = "w0";
  closed.plane = Plane{Vector3d(0, 1, 0), 0.0};
  g.doors.push_back(closed);
  SgDoor open = closed;
  open.id = "d1";
  open.centroid = {5.55, 1.0, 1};  // the leaf spans x 5.1 .. 6.0 at y = 1
  open.state = DoorState::kOpen;
  open.wall = "w1";
  open.plane = Plane{Vector3d(0, 1, 0), -1.0};
  g.doors.push_back(open);
  SgDoor stray = closed;  // its wall is unknown: drawn along its own plane
  stray.id = "d9";
  stray.wall = "w99";
  stray.centroid = {3, 3, 1};
  g.doors.push_back(stray);
  SgPassage doorway;
  doorway.id = "q0";
  doorway.centroid = {6, 1.45, 1};
  doorway.width = 0.9;
  doorway.height = 2;
  doorway.kind = PassageKind::kDoorway;
  doorway.traversable = true;
  doorway.wall = "w1";
  doorway.door = "d1";
  g.passages.push_back(doorway);
  SgPassage blocked = doorway;
  blocked.id = "q1";
  blocked.centroid = {4, 0, 1};
  blocked.traversable = false;
  blocked.wall = "w0";
  blocked.door = "d0";
  g.passages.push_back(blocked);
  SgPassage arch = doorway;
  arch.id = "q2";
  arch.centroid = {1.5, 0, 1.1};
  arch.width = 1.0;
  arch.kind = PassageKind::kArchway;
  arch.wall = "w0";
  arch.door.reset();
  g.passages.push_back(arch);
  SgPassage lost = arch;
  lost.id = "q9";
  lost.wall = "w99";
  g.passages.push_back(lost);
  g.windows.push_back({"n0", Vector3d(2.9, 0, 1.5), 0.8, 1.2, "w0"});
  g.windows.push_back({"n9", Vector3d(2.9, 2, 1.5), 0.8, 1.2, "w99"});
  g.rooms.push_back({"r0", {{0, 0}, {6, 0}, {6, 4}, {0, 4}}, {3, 2}, 24, RoomKind::kRoom, ""});
  for (int i = 0; i < 3; ++i)
    g.keyframes.push_back({nodeId('k', i), 1.0 * i, cameraAt({1.0 + 2 * i, 2, 1.4})});
  return g;
}

/// Checks that every element is closed in order; returns "" or what went wrong.
std::string tagBalance(const std::string& svg) {
  std::vector<std::string> open;
  for (std::size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
    const std::size_t end = svg.find('>', at);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(at);
    const std::string tag = svg.substr(at + 1, end - at - 1);
    if (tag.empty()) return "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      if (open.empty() || open.back() != tag.substr(1))
        return "unexpected </" + tag.substr(1) + ">";
      open.pop_back();
      continue;
    }
    if (tag.back() == '/') continue;
    open.push_back(tag.substr(0, tag.find_first_of(" \n")));
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

/// The text of the group with the given id, up to its first closing tag.
std::string group(const std::string& svg, const std::string& id) {
  const std::size_t at = svg.find("<g id=\"" + id + "\"");
  if (at == std::string::npos) return "";
  return svg.substr(at, svg.find("</g>", at) - at);
}

std::vector<double> numbersOf(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return {};
  std::vector<double> out;
  for (std::size_t i = 1; i < m.size(); ++i) out.push_back(std::stod(m[i]));
  return out;
}

void expectPixel(const std::vector<double>& xy, const Vector2d& expected) {
  ASSERT_EQ(xy.size(), 2u);
  EXPECT_NEAR(xy[0], expected.x(), 0.06);
  EXPECT_NEAR(xy[1], expected.y(), 0.06);
}

TEST(FloorPlanSvg, UpIsTheGroundNormalTowardsTheCameras) {
  SceneGraph g = smallBuilding();
  EXPECT_TRUE(floorPlanUp(g).isApprox(Vector3d::UnitZ()));  // the stored normal points down
  g.grounds.clear();
  EXPECT_TRUE(floorPlanUp(g).isApprox(Vector3d::UnitZ()));
  // A TUM-like world whose up is -y: the horizontal axes are x (right) and +z (page up), so the
  // picture is seen from above, not mirrored.
  SceneGraph tum;
  tum.grounds.push_back({"g0", Plane{Vector3d(0, 1, 0), 0.0}, 0, 0, 1});
  tum.keyframes.push_back({"k0", 0, cameraAt({0, -1.5, 0})});
  const SvgProjection pr = makeSvgProjection(tum);
  EXPECT_TRUE(pr.up.isApprox(-Vector3d::UnitY()));
  EXPECT_TRUE(pr.right.isApprox(Vector3d::UnitX()));
  EXPECT_TRUE(pr.forward.isApprox(Vector3d::UnitZ()));
  EXPECT_TRUE(pr.right.cross(pr.forward).isApprox(pr.up));
}

TEST(FloorPlanSvg, ProjectionMapsWorldMetresToPixels) {
  SvgOptions options;
  options.pixels_per_metre = 100;
  const SvgProjection pr = makeSvgProjection(smallBuilding(), options);
  EXPECT_DOUBLE_EQ(pr.scale, 100);
  const Vector2d o = pr.pixel({0, 0, 0});
  // x to the right, y up the page (SVG y down), height along up ignored.
  EXPECT_TRUE(pr.pixel({1, 2, 0}).isApprox(o + Vector2d(100, -200)));
  EXPECT_TRUE(pr.pixel({0, 0, 2.5}).isApprox(o));
  // The bounding box starts one margin inside the drawing: the leftmost thing drawn is the wall
  // end at x = 0, the bottom the closed door's swing allowance (0.9 m below y = 0).
  EXPECT_NEAR(o.x(), pr.drawing_min.x() + options.margin_px, 1e-9);
  EXPECT_NEAR(pr.pixel({0, -0.9, 0}).y(), pr.drawing_max.y() - options.margin_px, 1e-9);
  EXPECT_LE(pr.drawing_max.x(), pr.width_px);
  EXPECT_LT(pr.drawing_max.y(), pr.height_px);  // the legend lies below the drawing
}

TEST(FloorPlanSvg, LargeBuildingsAreScaledDownToTheMaximumWidth) {
  SceneGraph g;
  g.walls.push_back({"w0",
                     Plane{Vector3d(0, 1, 0), 0.0},
                     {Vector3d(0, 0, 0), Vector3d(100, 0, 0)},
                     0,
                     2.5,
                     100,
                     1,
                     1});
  const SvgProjection pr = makeSvgProjection(g);
  EXPECT_LE(pr.width_px, 1600);
  EXPECT_NEAR(pr.scale, (1600 - 2 * 40) / 100.0, 1e-9);
}

TEST(FloorPlanSvg, DrawsEveryLayerWithItsClassAndId) {
  SceneGraph g = smallBuilding();
  SvgOptions options;
  options.title = "Test <office> & co\x01";
  options.route = {{1, 2, 0}, {5, 2, 0}, {6.5, 1.45, 0}};
  const std::string svg = floorPlanSvg(g, options);
  ASSERT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(tagBalance(svg), "");
  EXPECT_NE(svg.find("Test &lt;office&gt; &amp; co?"), std::string::npos);
  for (const char* expected :
       {"<g id=\"w0\" class=\"wall\"", "<g id=\"w1\" class=\"wall\"",
        "<g id=\"d0\" class=\"door door-closed\"", "<g id=\"d1\" class=\"door door-open\"",
        "<g id=\"q0\" class=\"passage passage-doorway\"",
        "<g id=\"q1\" class=\"passage passage-doorway passage-blocked\"",
        "<g id=\"q2\" class=\"passage passage-archway\"", "<g id=\"n0\" class=\"window\"",
        "<g id=\"r0\" class=\"room\"", "<g id=\"trajectory\" class=\"trajectory\"",
        "<g id=\"route\" class=\"route\"", "<title>d1: door open, 0.90 m wide, wall w1</title>",
        "id=\"legend\"", "id=\"scale-bar\""}) {
    EXPECT_NE(svg.find(expected), std::string::npos) << expected;
  }
  // Unknown host walls: passages and windows are skipped, a closed door uses its own plane.
  EXPECT_EQ(svg.find("id=\"q9\""), std::string::npos);
  EXPECT_EQ(svg.find("id=\"n9\""), std::string::npos);
  EXPECT_NE(svg.find("<g id=\"d9\" class=\"door door-closed\""), std::string::npos);

  // Elements sit where the projection puts them.
  const SvgProjection pr = makeSvgProjection(g, options);
  const std::string num = "(-?[0-9.]+)";
  const std::string wall = group(svg, "w0");
  expectPixel(numbersOf(wall, "x1=\"" + num + "\" y1=\"" + num + "\""), pr.pixel({0, 0, 0}));
  expectPixel(numbersOf(wall, "x2=\"" + num + "\" y2=\"" + num + "\""), pr.pixel({6, 0, 0}));
  // The open leaf runs from its hinge (the end on the host wall) to the free edge, and its swing
  // starts where the free edge lies when shut: along w1 over the doorway.
  const std::string leaf = group(svg, "d1");
  const std::string line = leaf.substr(leaf.find("<line"));
  expectPixel(numbersOf(line, "x1=\"" + num + "\" y1=\"" + num + "\""), pr.pixel({6, 1, 0}));
  expectPixel(numbersOf(line, "x2=\"" + num + "\" y2=\"" + num + "\""), pr.pixel({5.1, 1, 0}));
  expectPixel(numbersOf(leaf, "d=\"M" + num + "," + num), pr.pixel({6, 1.9, 0}));
  // The room polygon's corners.
  expectPixel(numbersOf(group(svg, "r0"), "points=\"" + num + "," + num), pr.pixel({0, 0, 0}));

  // Legible text: no font under 11 px.
  const std::regex font("font-size=\"([0-9.]+)\"");
  int fonts = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), font); it != std::sregex_iterator();
       ++it, ++fonts) {
    EXPECT_GE(std::stod((*it)[1]), 11.0);
  }
  EXPECT_GT(fonts, 10);
}

// docs/floorplan_svg.md: "`corridor` below" the room id. With the trajectory's start marker
// just under the centroid (as in the demo), the tag used to move above the id while the id kept
// its place; now the two move together.
TEST(FloorPlanSvg, TheCorridorTagStaysUnderTheRoomId) {
  SceneGraph g;
  g.rooms.push_back(
      {"r0", {{0, 0}, {10, 0}, {10, 2}, {0, 2}}, {5, 1}, 20, RoomKind::kCorridor, ""});
  g.keyframes.push_back({"k0", 0, cameraAt({5, 0.75, 1.4})});  // 20 px under the centroid
  g.keyframes.push_back({"k1", 1, cameraAt({8, 0.75, 1.4})});
  const std::string svg = floorPlanSvg(g);
  const std::string num = "(-?[0-9.]+)";
  // The second <text> of each label is the visible one (the first is its white halo).
  auto textAt = [&](const std::string& what) {
    const std::regex text("<text x=\"" + num + "\" y=\"" + num + "\"[^>]*>" + what + "</text>");
    std::vector<Vector2d> at;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator();
         ++it) {
      at.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
    }
    return at;
  };
  const auto id = textAt("r0"), tag = textAt("corridor");
  ASSERT_EQ(id.size(), 2u);
  ASSERT_EQ(tag.size(), 2u);
  EXPECT_GT(tag[1].y(), id[1].y()) << "the corridor tag is above the id";
  EXPECT_NEAR(tag[1].x(), id[1].x(), 1e-6);
  EXPECT_LT(tag[1].y() - id[1].y(), 25.0);  // right under it, not a line further
}

TEST(FloorPlanSvg, EmptyGraphWritesAValidPicture) {
  test::TempDir dir;
  const SceneGraph empty;
  writeFloorPlanSvg(dir / "floorplan.svg", empty);
  std::ifstream in(dir / "floorplan.svg");
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(tagBalance(svg), "");
  EXPECT_EQ(svg, floorPlanSvg(empty));
  EXPECT_EQ(svg.find("class=\"wall\""), std::string::npos);
  const SvgProjection pr = makeSvgProjection(empty);
  EXPECT_GT(pr.width_px, 0);
  EXPECT_GT(pr.height_px, 0);
  EXPECT_TRUE(pr.up.isApprox(Vector3d::UnitZ()));
}

TEST(FloorPlanSvg, DegenerateNodesDoNotBreakThePicture) {
  SceneGraph g;
  SgWall dot;  // a wall of zero length whose plane is horizontal: nothing to draw along
  dot.id = "w0";
  dot.plane = Plane{Vector3d::UnitZ(), 0.0};
  g.walls.push_back(dot);
  SgDoor d;
  d.id = "d0";
  d.state = DoorState::kOpen;
  d.width = 0.8;
  d.wall = "w0";
  d.plane = Plane{Vector3d::UnitZ(), 0.0};  // no horizontal direction in it
  g.doors.push_back(d);
  g.passages.push_back(
      {"q0", Vector3d::Zero(), 0.0, 0.0, PassageKind::kUnknown, true, "w0", "d7", 0, 0, false,
       std::nullopt});
  g.rooms.push_back(
      {"r0", {{0, 0}, {1, 0}}, {0, 0}, 0, RoomKind::kRoom, ""});  // two corners: no polygon
  const std::string svg = floorPlanSvg(g);
  EXPECT_EQ(tagBalance(svg), "");
  EXPECT_EQ(svg.find("id=\"d0\""), std::string::npos);
  EXPECT_EQ(svg.find("id=\"r0\""), std::string::npos);
}

}  // namespace
}  // namespace lintel::io
