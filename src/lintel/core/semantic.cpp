#include "lintel/core/semantic.hpp"

#include <array>

namespace lintel {
namespace {
constexpr std::array<std::string_view, kSemanticClassCount> kNames = {
    "other", "wall", "floor", "ceiling", "door", "window", "furniture"};
}

std::string_view semanticClassName(SemanticClass c) {
  auto i = static_cast<std::size_t>(c);
  return i < kNames.size() ? kNames[i] : std::string_view("other");
}

std::optional<SemanticClass> semanticClassFromName(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<SemanticClass>(i);
  }
  return std::nullopt;
}

}  // namespace lintel
