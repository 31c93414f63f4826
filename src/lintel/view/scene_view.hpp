#pragma once
// What `lintel view` puts into its page (docs/viewer.md): the scene graph turned into world
// geometry the browser only has to draw (wall and door quads, passage frames, room outlines
// lifted to their storey, keyframe cameras), every node's attributes for the side panel, and the
// routes of `lintel route` between every pair of rooms, precomputed. The geometry is made here,
// once, in C++ beside the code that wrote the graph, so the page holds no second copy of the
// rules (plan frame, extents, floor heights) and the tests of this layer check it without a
// browser.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "lintel/core/scene_graph.hpp"
#include "lintel/io/ply.hpp"
#include "lintel/io/trajectory.hpp"

namespace lintel::view {

inline constexpr const char* kViewFormat = "lintel-view";
inline constexpr int kViewVersion = 1;

/// The placeholder of the page template that the view data replaces.
inline constexpr std::string_view kDataPlaceholder = "<!--LINTEL_VIEW_DATA-->";

struct ViewInputs {
  std::string title;                                    ///< shown in the page's header
  std::optional<std::vector<io::StampedPose>> trajectory;  ///< --trajectory (else the keyframes)
  std::optional<io::PointCloud> points;                 ///< --ply (walls.ply of lintel map)
  /// Points beyond this are thinned by a regular stride, so a page stays a few MB.
  std::size_t max_points = 100000;
  /// Routes are precomputed for every ordered pair of rooms: with their metric path (the grid
  /// search of lintel route) up to this many rooms; above it, the same rooms and passages drawn
  /// straight through the passages' centres (100 rooms are 9,900 routes).
  std::size_t max_metric_route_rooms = 40;
  /// Above this many rooms no routes are precomputed (150 rooms: 22,350 routes, some 4 MB).
  std::size_t max_route_rooms = 150;
};

/// The page's data (format lintel-view, version 1; docs/viewer.md "Page data").
nlohmann::json viewData(const SceneGraph& graph, const ViewInputs& inputs);

/// `page_template` with its one kDataPlaceholder replaced by `data` in a
/// <script type="application/json"> element ('<', '>' and '&' written as \u escapes, so no text
/// of the graph can end the element). Throws DataError when the template has no placeholder.
std::string viewPage(std::string_view page_template, const nlohmann::json& data);

}  // namespace lintel::view
