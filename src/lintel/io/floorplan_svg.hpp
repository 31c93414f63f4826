#pragma once
// floorplan.svg: a top-down picture of a scene graph for a person to read at a glance
// (docs/floorplan_svg.md): rooms, walls, windows, passages by kind, doors closed or open, the
// camera trajectory and an optional route, with a legend, a scale bar and a title.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/scene_graph.hpp"

namespace lintel::io {

struct SvgOptions {
  std::string title = "Lintel floor plan";
  /// A route to draw on top (world points, e.g. from a route planner); empty: none.
  std::vector<Eigen::Vector3d> route;
  double pixels_per_metre = 80;  ///< preferred scale, lowered to fit the caps below
  double max_width_px = 1600;    ///< the page is at most this wide
  double max_height_px = 1600;   ///< and the drawing (without title and legend) this tall
  double margin_px = 40;         ///< empty space around the drawing
  double wall_thickness = 0.12;  ///< metres; SgWall has no thickness yet, so every wall uses it
  bool trajectory = true;        ///< draw the keyframe positions
  bool legend = true;            ///< legend and scale bar below the drawing
  bool label_openings = true;    ///< ids of doors, passages and windows beside them
};

/// The mapping from world points to page pixels. The picture looks down `up`; `right` and
/// `forward` span the horizontal plane with right x forward = up (never mirrored), and a point's
/// horizontal coordinates are (right . p, forward . p): for up = +z exactly world (x, y). Room
/// polygons and centroids (SgRoom) are taken to be in these coordinates. SVG y grows downwards,
/// so pixel = (offset.x + scale h.x, offset.y - scale h.y).
struct SvgProjection {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  Eigen::Vector3d forward = Eigen::Vector3d::UnitY();
  double scale = 80;                                      ///< pixels per metre
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();       ///< pixel of horizontal (0, 0)
  double width_px = 0, height_px = 0;                     ///< the whole page
  Eigen::Vector2d drawing_min = Eigen::Vector2d::Zero();  ///< pixel box of the drawing area
  Eigen::Vector2d drawing_max = Eigen::Vector2d::Zero();  ///< (bounding box plus margin)

  Eigen::Vector2d horizontal(const Eigen::Vector3d& p_world) const {
    return {right.dot(p_world), forward.dot(p_world)};
  }
  Eigen::Vector2d pixelOfHorizontal(const Eigen::Vector2d& h) const {
    return {offset.x() + scale * h.x(), offset.y() - scale * h.y()};
  }
  Eigen::Vector2d pixel(const Eigen::Vector3d& p_world) const {
    return pixelOfHorizontal(horizontal(p_world));
  }
};

/// World up for the picture: the first ground's normal, oriented towards the mean keyframe
/// position (the cameras are above the floor); +z when the graph has no ground.
Eigen::Vector3d floorPlanUp(const SceneGraph& graph);

/// The projection writeFloorPlanSvg uses: axes from floorPlanUp, the scale and page fitted to the
/// bounding box of everything drawn (a 2 m x 2 m box around the origin when nothing is).
SvgProjection makeSvgProjection(const SceneGraph& graph, const SvgOptions& options = {});

/// The SVG document as text. A node whose host wall is unknown is skipped (passages, windows)
/// or drawn without it (a closed door along its own plane, an open leaf without its swing);
/// degenerate geometry is skipped. Never throws on graph content.
std::string floorPlanSvg(const SceneGraph& graph, const SvgOptions& options = {});

/// Writes floorPlanSvg to `path`, atomically; throws IoError naming the file on failure.
void writeFloorPlanSvg(const std::filesystem::path& path, const SceneGraph& graph,
                       const SvgOptions& options = {});

}  // namespace lintel::io
