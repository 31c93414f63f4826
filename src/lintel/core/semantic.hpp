#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace lintel {

/// The semantic classes Lintel reasons about. Label images from any segmenter are mapped onto
/// these by a class map (see docs/datasets.md).
enum class SemanticClass : std::uint8_t {
  kOther = 0,  ///< anything else, including unlabelled pixels and wall decals
  kWall = 1,
  kFloor = 2,
  kCeiling = 3,
  kDoor = 4,
  kWindow = 5,
  kFurniture = 6,
};
inline constexpr int kSemanticClassCount = 7;

/// Lower-case name ("wall", "floor", ...).
std::string_view semanticClassName(SemanticClass c);
/// The class of a lower-case name, or nullopt for an unknown name.
std::optional<SemanticClass> semanticClassFromName(std::string_view name);

}  // namespace lintel
