#pragma once
// A building as the simulator knows it: storeys, walls as 2D segments, openings hosted by walls,
// rooms, objects and wall decals. The JSON form is documented in docs/floorplan.md and read and
// written by io/floorplan_json. World frame: x, y on the floor, z up, metres.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/vocabulary.hpp"

namespace lintel::sim {

struct Storey {
  std::string id = "s0";
  double elevation = 0.0;       ///< floor height, metres
  double ceiling_height = 2.7;  ///< above the floor
};

struct Wall {
  std::string id;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< centreline (x0, y0)
  Eigen::Vector2d end = Eigen::Vector2d::Zero();    ///< centreline (x1, y1)
  double thickness = 0.12;
  double height = 2.7;
  std::size_t storey = 0;  ///< index into FloorPlan::storeys

  double length() const { return (end - start).norm(); }
  Eigen::Vector2d direction() const { return (end - start).normalized(); }
  /// The unit normal pointing to the left of start -> end: the "+" side of the wall.
  Eigen::Vector2d normal() const {
    const Eigen::Vector2d t = direction();
    return {-t.y(), t.x()};
  }
  /// The point at distance `u` along the centreline from start.
  Eigen::Vector2d at(double u) const { return start + u * direction(); }
};

enum class OpeningKind { kDoor, kDoorway, kArchway, kWindow };

/// How a door leaf or a casing is finished. kWood is the simulator's original mid-brown leaf,
/// the default, so floor plans written before finishes existed look as they did; kWallPaint
/// takes the colour of the host wall (the flush, hard-to-see door).
enum class FinishKind { kWood, kDarkWood, kLightWood, kPaint, kWallPaint };

struct Finish {
  FinishKind kind = FinishKind::kWood;
  Eigen::Vector3d color{242, 242, 236};  ///< kPaint only: RGB, 0-255
};

/// A door leaf hinged at one side of its opening. The leaf is kLeafThickness thick; closed, it
/// stands in the middle of its wall, so each face is set back (thickness - 0.04) / 2 from the
/// wall's faces.
struct DoorLeaf {
  DoorState state = DoorState::kClosed;
  double angle_deg = 0.0;     ///< how far the leaf is swung from the wall (open doors)
  bool hinge_at_end = false;  ///< hinge at the opening's edge nearer the wall's end (else start)
  int swing_side = +1;        ///< +1: into the wall's normal side, -1: the other side
  Finish finish;
  double handle_height = 0.0;  ///< of the handles (both faces) above the floor; 0: no handle
};
constexpr double kLeafThickness = 0.04;

/// The frame (architrave) around a door or doorway, on both faces of the wall: two jambs and a
/// head `width` wide, standing `proud` of the wall's face. width 0: no casing.
struct Casing {
  double width = 0.0;
  double proud = 0.015;
  Finish finish{FinishKind::kPaint};
  bool present() const { return width > 0.0; }
};

struct Opening {
  std::string id;
  std::size_t wall = 0;  ///< index into FloorPlan::walls
  OpeningKind kind = OpeningKind::kDoorway;
  double offset = 0.0;  ///< centre along the wall from its start, metres
  double width = 0.9;
  double height = 2.1;         ///< doors, doorways, archways: from the floor to the top (apex)
  double sill = 0.0;           ///< windows: bottom above the floor
  double spring_height = 0.0;  ///< archways: where the arch starts (0: height - width / 2)
  DoorLeaf leaf;               ///< doors only
  Casing casing;               ///< doors and doorways only

  bool traversable() const {
    return kind == OpeningKind::kDoorway || kind == OpeningKind::kArchway ||
           (kind == OpeningKind::kDoor && leaf.state == DoorState::kOpen);
  }
  double bottom() const { return kind == OpeningKind::kWindow ? sill : 0.0; }
  double top() const { return bottom() + height; }
  /// Archway spring height, resolved.
  double springHeight() const;
};

struct Room {
  std::string id;
  std::string name;
  std::vector<Eigen::Vector2d> polygon;  ///< open ring (the JSON form repeats the first point)
  std::size_t storey = 0;
};

/// Wardrobes and tall cabinets are door-sized fronts standing proud of a wall, with handles:
/// distractors for a geometric door detector.
enum class ObjectClass { kCabinet, kShelf, kTable, kWardrobe, kTallCabinet };

struct Object {
  std::string id;
  ObjectClass cls = ObjectClass::kCabinet;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector3d size{0.8, 0.45, 1.9};  ///< along its yaw axis, across, height
  double yaw_deg = 0.0;
  std::size_t storey = 0;
};

/// A thin patch on a wall face (poster, whiteboard): other colour, NOT an opening.
struct Decal {
  std::string id;
  std::string kind = "poster";
  std::size_t wall = 0;
  int side = +1;        ///< which face of the wall (+1: the normal side)
  double offset = 0.0;  ///< centre along the wall
  double bottom = 1.0;
  double width = 0.6;
  double height = 0.8;
};

/// A shallow recess in one face of a wall (door-sized or not): the wall is thinner there. Its
/// back stands behind the wall's face as a closed leaf does, but it is NOT an opening.
struct Niche {
  std::string id;
  std::size_t wall = 0;
  int side = +1;        ///< which face of the wall it is cut into (+1: the normal side)
  double offset = 0.0;  ///< centre along the wall
  double bottom = 0.0;
  double width = 0.9;
  double height = 2.0;
  double depth = 0.06;  ///< into the wall from its face
};

struct FloorPlan {
  std::string name;
  std::vector<Storey> storeys{Storey{}};
  std::vector<Wall> walls;
  std::vector<Opening> openings;
  std::vector<Room> rooms;
  std::vector<Object> objects;
  std::vector<Decal> decals;
  std::vector<Niche> niches;
};

/// Where a door leaf stands: its hinge line (2D) and the direction from the hinge to the free
/// edge. An open leaf turns about a hinge at the wall face on its swing side; a closed one sits
/// in the middle of the wall.
struct LeafPlacement {
  Eigen::Vector2d hinge = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  double width = 0.0;
  Eigen::Vector2d center() const;
};
LeafPlacement leafPlacement(const Wall& wall, const Opening& door);

/// Checks geometric consistency; throws DataError naming the JSON path of the first problem
/// (for example "openings[2]: overlaps openings[1] on wall w3").
void validateFloorPlan(const FloorPlan& plan);

/// Index of the room whose polygon contains p (on the given storey), or nullopt.
std::optional<std::size_t> roomAt(const FloorPlan& plan, const Eigen::Vector2d& p);

bool pointInPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
double polygonArea(const std::vector<Eigen::Vector2d>& polygon);
/// Signed area of an open ring: positive when it runs counter-clockwise.
double signedPolygonArea(const std::vector<Eigen::Vector2d>& polygon);
/// Distance from p to the segment a-b.
double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b);
/// Distance from p to the outline of an open ring.
double distanceToOutline(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
/// How far along the ray from + t * direction the ring's outline is first met for t > beyond;
/// infinity when it never is.
double rayToOutline(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& from,
                    const Eigen::Vector2d& direction, double beyond);

std::string_view openingKindName(OpeningKind kind);
std::string_view objectClassName(ObjectClass cls);
std::string_view finishKindName(FinishKind kind);
/// The casing's extent along its wall (u) and its top, when present.
double casingLow(const Opening& o);
double casingHigh(const Opening& o);
double casingTop(const Opening& o);

}  // namespace lintel::sim
