#pragma once
// As-planned against as-built: a map (scene graph) aligned to one storey of a building model,
// and every door, doorway and wall of the model reported as matched, misaligned (deviating) or
// missing, every detected passage and wall the model lacks as unexpected. docs/bim.md "Checking
// a map against the model" gives the rules and the report format.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "lintel/bim/building_model.hpp"
#include "lintel/core/scene_graph.hpp"

namespace lintel::bim {

/// The rotation that turns a map's up direction onto +z (the shortest one): what the check
/// aligns in plan and the export writes.
Eigen::Matrix3d levelling(const Eigen::Vector3d& up);

/// Map to model in plan, after levelling the map by its up direction: model = R(yaw) map + t.
struct PlanAlignment {
  Eigen::Matrix3d level = Eigen::Matrix3d::Identity();  ///< turns the map's up onto +z
  double yaw = 0.0;                                     ///< radians
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  double residual_m = 0.0;  ///< RMS distance of the inlier walls' ends to their model lines
  int inlier_walls = 0;
  int map_walls = 0;  ///< map walls long enough to align with
  bool automatic = true;

  /// A map point (world) in the model's plan.
  Eigen::Vector2d toModel(const Eigen::Vector3d& map_point) const;
  Eigen::Matrix4d matrix() const;  ///< the same as a 4x4 rigid transform (z: levelled height)
};

struct CheckOptions {
  double door_tolerance = 0.25;    ///< m; a detected passage this close is matched, farther ...
  double door_radius = 1.2;        ///< m; ... up to this misaligned, beyond it another passage
  double wall_offset = 0.1;        ///< m; a map wall this close to a model wall's line ...
  double wall_angle_deg = 3.0;     ///< ... and this parallel is matched; ...
  double wall_deviation = 0.6;     ///< m; ... up to this off (and wall_deviation_angle_deg) ...
  double wall_deviation_angle_deg = 15.0;  ///< ... deviating; beyond, unexpected / missing
  double min_map_wall = 0.5;       ///< m; shorter map walls are not judged
};

/// The automatic alignment: yaw and translation from wall correspondences (RANSAC over pairs of
/// non-parallel walls, then least squares on the inliers), robust to walls missing on either
/// side. Throws DataError when the map has fewer than two non-parallel walls to align with.
PlanAlignment alignToModel(const SceneGraph& map, const BuildingModel& model, std::size_t storey);

/// The alignment given as a 4x4 map-to-model matrix (JSON: {"T_model_map": [[...], ...]}).
PlanAlignment alignmentFromMatrix(const Eigen::Matrix4d& T_model_map);
/// Reads a file holding {"T_model_map": 4x4 rows}; throws ParseError naming the file and key.
PlanAlignment readAlignment(const std::string& file);

enum class CheckStatus { kMatched, kMisaligned, kMissing, kUnexpected, kUnobserved };
std::string_view checkStatusName(CheckStatus status, bool wall = false);

struct OpeningCheck {
  CheckStatus status = CheckStatus::kMatched;
  std::optional<std::size_t> model;  ///< index into BuildingModel::openings (none: unexpected)
  std::string detected;              ///< the passage's id ("" when none)
  Eigen::Vector2d model_at = Eigen::Vector2d::Zero(), detected_at = Eigen::Vector2d::Zero();
  double offset = 0.0;  ///< m, in plan, when both exist
};

struct WallCheck {
  CheckStatus status = CheckStatus::kMatched;  ///< kMisaligned reads "deviating" for walls
  std::optional<std::size_t> model;            ///< index into BuildingModel::walls
  std::vector<std::string> detected;           ///< map walls on it
  double offset = 0.0, angle_deg = 0.0;        ///< of the best of them
};

struct CheckReport {
  std::string model_file;
  std::size_t storey = 0;
  PlanAlignment alignment;
  std::vector<OpeningCheck> openings;
  std::vector<WallCheck> walls;
  std::vector<std::size_t> visited_spaces;  ///< spaces a keyframe stood in: the observed part

  std::size_t count(CheckStatus status, bool walls_not_openings = false) const;
};

CheckReport checkMap(const SceneGraph& map, const BuildingModel& model, std::size_t storey,
                     const PlanAlignment& alignment, const CheckOptions& options = {});

/// The model as a prior on the map's passages (lintel map --bim): each passage the check matched
/// to a model door or opening gets that one's id (SgPassage::bim_id), and half of its doubt goes
/// (confidence c -> 1 - (1 - c) / 2). Returns how many passages matched.
std::size_t applyModelPrior(SceneGraph& map, const CheckReport& report, const BuildingModel& model);

nlohmann::json checkReportToJson(const CheckReport& report, const BuildingModel& model);
/// The plan view: the model's walls and doors, the aligned map's walls and passages, and every
/// finding marked (docs/bim.md).
std::string checkReportSvg(const CheckReport& report, const BuildingModel& model,
                           const SceneGraph& map);

}  // namespace lintel::bim
