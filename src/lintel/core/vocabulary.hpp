#pragma once
// The closed vocabularies of the scene graph (and of the simulator's plans and ground truth),
// as enums in code and as the words of docs/scene_graph.md in files.
#include <optional>
#include <string_view>

namespace lintel {

/// The closed vocabularies of the graph, written as the words of docs/scene_graph.md.
enum class DoorState { kClosed, kOpen };
enum class PassageKind { kDoorway, kArchway, kUnknown };
enum class RoomKind { kRoom, kCorridor };
enum class Relation {
  kObserves,       ///< keyframe -> wall, ground or door
  kDoorInWall,     ///< door -> its host wall
  kPassageInWall,  ///< passage -> its wall
  kPassageDoor,    ///< passage -> the door in it
  kWindowInWall,   ///< window -> its wall
  kJoins,          ///< passage -> each room on its sides
  kRoomBoundedBy,  ///< room -> a wall along its outline
  kFloorHasRoom,   ///< floor -> room
};
/// The cues that found a door, as bits of a set (SgDoor::evidence): its label images, or on the
/// geometric path a leaf recessed behind its wall's face, of another colour, inside a casing,
/// with a handle standing out of it, or an open leaf: a door-sized plane hinged at its wall.
enum class DoorEvidence : unsigned {
  kLabels = 1,
  kDepth = 2,
  kColour = 4,
  kCasing = 8,
  kHandle = 16,
  kLeaf = 32
};
constexpr unsigned bit(DoorEvidence e) { return static_cast<unsigned>(e); }

/// The word a value is written as ("closed", "archway", "corridor", "passage_in_wall", ...).
std::string_view toString(DoorState state);
std::string_view toString(PassageKind kind);
std::string_view toString(RoomKind kind);
std::string_view toString(Relation relation);
std::string_view toString(DoorEvidence evidence);
/// The value a word names, or nullopt when it names none.
std::optional<DoorState> parseDoorState(std::string_view word);
std::optional<PassageKind> parsePassageKind(std::string_view word);
std::optional<RoomKind> parseRoomKind(std::string_view word);
std::optional<Relation> parseRelation(std::string_view word);
std::optional<DoorEvidence> parseDoorEvidence(std::string_view word);
/// Every DoorEvidence value, in the order files list them.
inline constexpr DoorEvidence kDoorEvidences[] = {DoorEvidence::kLabels, DoorEvidence::kDepth,
                                                  DoorEvidence::kColour, DoorEvidence::kCasing,
                                                  DoorEvidence::kHandle, DoorEvidence::kLeaf};

}  // namespace lintel
