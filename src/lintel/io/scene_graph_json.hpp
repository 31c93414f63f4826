#pragma once
#include <filesystem>

#include <nlohmann/json_fwd.hpp>

#include "lintel/core/scene_graph.hpp"

namespace lintel::io {

inline constexpr const char* kSceneGraphFormat = "lintel-scene-graph";
/// Version 2 added walls[].thickness; version 1 files are still read (thickness 0).
inline constexpr int kSceneGraphVersion = 2;

nlohmann::json sceneGraphToJson(const SceneGraph& graph);
/// Reads scene_graph.json (docs/scene_graph.md); errors name the file and JSON path.
SceneGraph sceneGraphFromJson(const nlohmann::json& j, const std::filesystem::path& file);
SceneGraph readSceneGraph(const std::filesystem::path& file);
void writeSceneGraph(const std::filesystem::path& file, const SceneGraph& graph);
/// Graphviz: one node per entity (keyframes left out), edges for the relations.
void writeSceneGraphDot(const std::filesystem::path& file, const SceneGraph& graph);

}  // namespace lintel::io
