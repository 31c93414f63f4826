#include "lintel/core/vocabulary.hpp"

#include <array>
#include <utility>

namespace lintel {

namespace {

// Each vocabulary once: its values and their words, in one table.
template <typename E, std::size_t N>
using Words = std::array<std::pair<E, std::string_view>, N>;

constexpr Words<DoorState, 2> kDoorStates{
    {{DoorState::kClosed, "closed"}, {DoorState::kOpen, "open"}}};
constexpr Words<PassageKind, 3> kPassageKinds{{{PassageKind::kDoorway, "doorway"},
                                               {PassageKind::kArchway, "archway"},
                                               {PassageKind::kUnknown, "unknown"}}};
constexpr Words<RoomKind, 2> kRoomKinds{
    {{RoomKind::kRoom, "room"}, {RoomKind::kCorridor, "corridor"}}};
constexpr Words<Relation, 8> kRelations{{{Relation::kObserves, "observes"},
                                         {Relation::kDoorInWall, "door_in_wall"},
                                         {Relation::kPassageInWall, "passage_in_wall"},
                                         {Relation::kPassageDoor, "passage_door"},
                                         {Relation::kWindowInWall, "window_in_wall"},
                                         {Relation::kJoins, "joins"},
                                         {Relation::kRoomBoundedBy, "room_bounded_by"},
                                         {Relation::kFloorHasRoom, "floor_has_room"}}};
constexpr Words<DoorEvidence, 6> kDoorEvidenceWords{{{DoorEvidence::kLabels, "labels"},
                                                     {DoorEvidence::kDepth, "depth"},
                                                     {DoorEvidence::kColour, "colour"},
                                                     {DoorEvidence::kCasing, "casing"},
                                                     {DoorEvidence::kHandle, "handle"},
                                                     {DoorEvidence::kLeaf, "leaf"}}};

template <typename E, std::size_t N>
std::string_view wordOf(const Words<E, N>& words, E value) {
  for (const auto& [v, word] : words) {
    if (v == value) return word;
  }
  return "?";
}

template <typename E, std::size_t N>
std::optional<E> valueOf(const Words<E, N>& words, std::string_view word) {
  for (const auto& [v, w] : words) {
    if (w == word) return v;
  }
  return std::nullopt;
}

}  // namespace

std::string_view toString(DoorState v) { return wordOf(kDoorStates, v); }
std::string_view toString(PassageKind v) { return wordOf(kPassageKinds, v); }
std::string_view toString(RoomKind v) { return wordOf(kRoomKinds, v); }
std::string_view toString(Relation v) { return wordOf(kRelations, v); }
std::string_view toString(DoorEvidence v) { return wordOf(kDoorEvidenceWords, v); }
std::optional<DoorState> parseDoorState(std::string_view w) { return valueOf(kDoorStates, w); }
std::optional<PassageKind> parsePassageKind(std::string_view w) {
  return valueOf(kPassageKinds, w);
}
std::optional<RoomKind> parseRoomKind(std::string_view w) { return valueOf(kRoomKinds, w); }
std::optional<Relation> parseRelation(std::string_view w) { return valueOf(kRelations, w); }
std::optional<DoorEvidence> parseDoorEvidence(std::string_view w) {
  return valueOf(kDoorEvidenceWords, w);
}

}  // namespace lintel
