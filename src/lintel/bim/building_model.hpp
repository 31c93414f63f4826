#pragma once
// A building as its as-planned model (IFC) describes it, reduced to what Lintel maps: storeys,
// straight walls, the doors, doorways and windows in them, and the spaces (rooms) the doors join.
// Plain data, no IFC types: io of the IFC file is in ifc_import. World frame of the model, z up,
// metres (the file's own length unit is converted on import). docs/bim.md gives the rules.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lintel::bim {

struct BimStorey {
  std::string id;  ///< the IFC GlobalId
  std::string name;
  double elevation = 0.0;  ///< of its floor, metres
};

/// A straight wall: its centre line in plan, its thickness and its vertical extent.
struct BimWall {
  std::string id;  ///< the IFC GlobalId
  std::string name;
  std::size_t storey = 0;  ///< the storey that contains it (standsOn says where it stands)
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  double thickness = 0.0;
  double bottom = 0.0;  ///< world z of its lowest point
  double top = 0.0;     ///< world z of its highest point

  double length() const { return (end - start).norm(); }
  Eigen::Vector2d direction() const { return (end - start).normalized(); }
  /// Unit normal to the left of start -> end (the "+" face).
  Eigen::Vector2d normal() const {
    const Eigen::Vector2d t = direction();
    return {-t.y(), t.x()};
  }
  /// Distance along the centre line from start of the projection of p.
  double along(const Eigen::Vector2d& p) const { return (p - start).dot(direction()); }
};

enum class BimOpeningKind {
  kDoor,     ///< an IfcDoor filling an opening of a wall
  kDoorway,  ///< an opening of a wall that reaches the floor and nothing fills
  kWindow,   ///< an IfcWindow, or an unfilled opening above the floor
};

/// A door, a doorway or a window: a hole in one wall.
struct BimOpening {
  std::string id;  ///< the IFC GlobalId of the door or window; of the opening for a doorway
  std::string name;
  BimOpeningKind kind = BimOpeningKind::kDoorway;
  std::size_t storey = 0;  ///< the storey its bottom is on (not always its wall's)
  std::size_t wall = 0;    ///< host wall, index into BuildingModel::walls
  double offset = 0.0;   ///< centre along the wall's centre line from its start
  double width = 0.0;    ///< of the hole, along the wall
  double bottom = 0.0;   ///< above the storey's floor
  double height = 0.0;   ///< of the hole
  double leaf_width = 0.0;   ///< doors: OverallWidth as the model states it (0: not stated)
  double leaf_height = 0.0;  ///< doors: OverallHeight (0: not stated)
  /// The spaces on the two sides of the wall at the opening (-side, +side): index into
  /// BuildingModel::spaces, or nullopt for the outside / no space.
  std::optional<std::size_t> space_minus, space_plus;

  double top() const { return bottom + height; }
  bool isPassageKind() const { return kind != BimOpeningKind::kWindow; }
  /// A door or doorway that joins two different spaces, or a space and the outside.
  bool joinsSpaces() const {
    return isPassageKind() && (space_minus || space_plus) && space_minus != space_plus;
  }
};

struct BimSpace {
  std::string id;  ///< the IFC GlobalId
  std::string name;       ///< IfcSpace.Name (often a number)
  std::string long_name;  ///< IfcSpace.LongName (often the room's name)
  std::size_t storey = 0;
  std::vector<Eigen::Vector2d> footprint;  ///< an open ring, counter-clockwise
  double floor = 0.0;                      ///< world z of its floor

  const std::string& label() const { return long_name.empty() ? name : long_name; }
};

struct BuildingModel {
  std::string file;
  std::string schema;           ///< IFC2X3, IFC4, ...
  double length_unit_m = 1.0;   ///< the file's length unit in metres
  std::vector<BimStorey> storeys;
  std::vector<BimWall> walls;
  std::vector<BimOpening> openings;
  std::vector<BimSpace> spaces;
  /// What the import skipped and why, one line each (a door with no host wall, ...).
  std::vector<std::string> notes;

  /// Index of the storey with this name or GlobalId; throws DataError listing the storeys.
  std::size_t storeyIndex(const std::string& name_or_id) const;
};

std::string_view openingKindName(BimOpeningKind kind);

/// Whether a wall stands on a storey: it spans that storey's walking band, 0.3 to 2.0 m above
/// its floor, whichever storey contains it (the Duplex holds upper-floor walls, 2.6 to 6 m up,
/// in the storey below). Models without heights (built in code, top 0) use the containment.
bool standsOn(const BuildingModel& model, const BimWall& wall, std::size_t storey);

/// Index of the space of `storey` whose footprint contains p, or nullopt.
std::optional<std::size_t> spaceAt(const BuildingModel& model, std::size_t storey,
                                   const Eigen::Vector2d& p);

}  // namespace lintel::bim
