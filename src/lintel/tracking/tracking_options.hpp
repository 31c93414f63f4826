#pragma once
#include <string>

#include "lintel/core/error.hpp"

namespace lintel::tracking {

/// The RGB-D tracker: features, dense alignment, keyframes, local bundle adjustment, loss and
/// bad-input handling (config section `tracking`, docs/tracking.md).
struct TrackingOptions {
  // Features.
  int orb_features = 1000;
  int orb_levels = 4;
  double orb_scale_factor = 1.2;
  int orb_fast_threshold = 7;
  int grid_cell_px = 40;
  double min_depth = 0.3;
  double max_depth = 6.0;
  double depth_edge_ratio = 0.04;
  bool colour_registered = true;
  // Matching.
  double match_window_px = 12.0;
  int match_max_hamming = 64;
  double match_ratio = 0.9;
  int local_map_keyframes = 6;
  // Pose estimate.
  double pnp_reprojection_px = 3.0;
  int pnp_iterations = 100;
  int min_inliers = 15;
  int refine_iterations = 8;
  int refine_coarse_iterations = 10;
  double feature_sigma_px = 1.0;
  int dense_stride = 2;
  double icp_max_distance = 0.10;
  double icp_weight = 0.3;
  double photometric_weight = 0.3;
  double photometric_sigma = 6.0;
  double photometric_min_gradient = 2.0;
  int photometric_per_cell = 2;
  double depth_sigma_a = 0.0012;
  double depth_sigma_b = 0.0019;
  double prior_translation_sigma = 0.02;
  double prior_rotation_sigma_deg = 1.5;
  double dense_min_inlier_ratio = 0.3;
  int dense_min_points = 300;
  // Keyframes.
  double keyframe_translation = 0.10;
  double keyframe_rotation_deg = 10.0;
  double keyframe_min_tracked_ratio = 0.7;
  // Back end.
  int ba_window = 6;
  int ba_iterations = 10;
  bool ba_async = true;
  double odometry_information_scale = 1.0;
  // Structural factors (issue 14): the mapper's walls, grounds and doors in the adjustment.
  bool structure_factors = true;
  double structure_max_points = 50;
  double structure_min_sigma = 0.01;
  int structure_anchor_keyframes = 3;
  double door_angle_sigma_deg = 10.0;
  double door_offset_sigma = 0.10;
  bool remap_refined = true;
  // Loop closure (issue 14): a return to an old keyframe, verified, then a pose graph.
  bool loop_closure = true;
  int loop_min_keyframe_gap = 40;
  double loop_search_radius = 1.5;
  double loop_search_angle_deg = 40.0;
  int loop_candidates = 3;
  int loop_min_inliers = 40;
  double loop_max_correction = 0.5;
  double loop_max_correction_deg = 10.0;
  int loop_cooldown_keyframes = 10;
  int loop_apply_after_keyframes = 5;
  double loop_chain_translation_sigma = 0.002;
  double loop_chain_rotation_sigma_deg = 0.05;
  // Loss, relocalisation and bad input.
  double max_speed = 3.0;
  double max_angular_speed_deg = 360.0;
  int reloc_candidates = 3;
  int reloc_min_inliers = 30;
  int reinit_after_lost = 5;
  double min_depth_fraction = 0.05;
  double black_max_level = 16.0;
  double depth_scale_tolerance = 1.5;
  int max_warnings_per_kind = 5;

  void validate() const {
    auto positive = [](const char* key, double v) {
      if (!(v > 0.0)) throw ConfigError("tracking." + std::string(key) + " must be positive");
    };
    auto atLeast = [](const char* key, int v, int lo) {
      if (v < lo)
        throw ConfigError("tracking." + std::string(key) + " must be >= " + std::to_string(lo));
    };
    atLeast("orb_features", orb_features, 50);
    atLeast("orb_levels", orb_levels, 1);
    if (!(orb_scale_factor > 1.0)) throw ConfigError("tracking.orb_scale_factor must exceed 1");
    atLeast("orb_fast_threshold", orb_fast_threshold, 1);
    atLeast("grid_cell_px", grid_cell_px, 8);
    if (!(min_depth > 0 && max_depth > min_depth)) {
      throw ConfigError("tracking.max_depth must exceed tracking.min_depth > 0");
    }
    positive("depth_edge_ratio", depth_edge_ratio);
    positive("match_window_px", match_window_px);
    if (match_max_hamming < 1 || match_max_hamming > 256) {
      throw ConfigError("tracking.match_max_hamming must be within 1..256");
    }
    if (!(match_ratio > 0 && match_ratio <= 1))
      throw ConfigError("tracking.match_ratio must be within (0, 1]");
    atLeast("local_map_keyframes", local_map_keyframes, 1);
    positive("pnp_reprojection_px", pnp_reprojection_px);
    atLeast("pnp_iterations", pnp_iterations, 1);
    atLeast("min_inliers", min_inliers, 6);
    atLeast("refine_iterations", refine_iterations, 1);
    atLeast("refine_coarse_iterations", refine_coarse_iterations, 0);
    positive("feature_sigma_px", feature_sigma_px);
    atLeast("dense_stride", dense_stride, 1);
    positive("icp_max_distance", icp_max_distance);
    if (!(icp_weight >= 0)) throw ConfigError("tracking.icp_weight must be >= 0");
    if (!(photometric_weight >= 0)) throw ConfigError("tracking.photometric_weight must be >= 0");
    positive("photometric_sigma", photometric_sigma);
    positive("photometric_min_gradient", photometric_min_gradient);
    atLeast("photometric_per_cell", photometric_per_cell, 1);
    positive("depth_sigma_a", depth_sigma_a);
    if (!(depth_sigma_b >= 0)) throw ConfigError("tracking.depth_sigma_b must be >= 0");
    positive("prior_translation_sigma", prior_translation_sigma);
    positive("prior_rotation_sigma_deg", prior_rotation_sigma_deg);
    if (!(dense_min_inlier_ratio > 0 && dense_min_inlier_ratio <= 1)) {
      throw ConfigError("tracking.dense_min_inlier_ratio must be within (0, 1]");
    }
    atLeast("dense_min_points", dense_min_points, 6);
    positive("keyframe_translation", keyframe_translation);
    positive("keyframe_rotation_deg", keyframe_rotation_deg);
    if (!(keyframe_min_tracked_ratio >= 0 && keyframe_min_tracked_ratio < 1)) {
      throw ConfigError("tracking.keyframe_min_tracked_ratio must be within [0, 1)");
    }
    atLeast("ba_window", ba_window, 2);
    atLeast("ba_iterations", ba_iterations, 0);
    if (!(odometry_information_scale >= 0)) {
      throw ConfigError("tracking.odometry_information_scale must be >= 0");
    }
    positive("structure_max_points", structure_max_points);
    positive("structure_min_sigma", structure_min_sigma);
    atLeast("structure_anchor_keyframes", structure_anchor_keyframes, 0);
    positive("door_angle_sigma_deg", door_angle_sigma_deg);
    positive("door_offset_sigma", door_offset_sigma);
    positive("max_speed", max_speed);
    positive("max_angular_speed_deg", max_angular_speed_deg);
    atLeast("loop_min_keyframe_gap", loop_min_keyframe_gap, 1);
    positive("loop_search_radius", loop_search_radius);
    positive("loop_search_angle_deg", loop_search_angle_deg);
    atLeast("loop_candidates", loop_candidates, 1);
    atLeast("loop_min_inliers", loop_min_inliers, 6);
    positive("loop_max_correction", loop_max_correction);
    positive("loop_max_correction_deg", loop_max_correction_deg);
    atLeast("loop_cooldown_keyframes", loop_cooldown_keyframes, 0);
    atLeast("loop_apply_after_keyframes", loop_apply_after_keyframes, 1);
    positive("loop_chain_translation_sigma", loop_chain_translation_sigma);
    positive("loop_chain_rotation_sigma_deg", loop_chain_rotation_sigma_deg);
    atLeast("reloc_candidates", reloc_candidates, 1);
    atLeast("reloc_min_inliers", reloc_min_inliers, 6);
    atLeast("reinit_after_lost", reinit_after_lost, 1);
    if (!(min_depth_fraction >= 0 && min_depth_fraction < 1)) {
      throw ConfigError("tracking.min_depth_fraction must be within [0, 1)");
    }
    positive("black_max_level", black_max_level);
    if (!(depth_scale_tolerance > 1))
      throw ConfigError("tracking.depth_scale_tolerance must exceed 1");
    atLeast("max_warnings_per_kind", max_warnings_per_kind, 0);
  }

  template <typename V>
  void visit(V&& v) {
    v("orb_features", orb_features, "ORB features kept per frame, spread over a grid");
    v("orb_levels", orb_levels, "ORB pyramid levels");
    v("orb_scale_factor", orb_scale_factor, "scale between ORB pyramid levels");
    v("orb_fast_threshold", orb_fast_threshold,
      "FAST corner threshold, 8-bit levels (low: plaster and bare walls still give corners)");
    v("grid_cell_px", grid_cell_px,
      "px; features are kept best-first per cell of this size, so that they cover the image");
    v("min_depth", min_depth, "m; a feature or dense point nearer than this has no depth");
    v("max_depth", max_depth, "m; ... or farther than this");
    v("depth_edge_ratio", depth_edge_ratio,
      "a feature whose 3 x 3 depth neighbourhood spans more than this fraction of its depth sits "
      "on an edge and gets no depth");
    v("colour_registered", colour_registered,
      "colour and depth are registered (TUM, SUN3D, the simulator); false (7-Scenes): no "
      "photometric term, and features weigh a hundredth, so that depth carries the pose");
    v("match_window_px", match_window_px,
      "px; a map point is searched this far around its predicted pixel (times the pyramid scale of "
      "the feature)");
    v("match_max_hamming", match_max_hamming,
      "bits; largest descriptor distance of a match (of 256)");
    v("match_ratio", match_ratio,
      "a match must be this much closer than the second best candidate");
    v("local_map_keyframes", local_map_keyframes,
      "the local map holds the points seen by this many recent keyframes");
    v("pnp_reprojection_px", pnp_reprojection_px, "px; RANSAC inlier threshold of the PnP");
    v("pnp_iterations", pnp_iterations, "RANSAC iterations of the PnP");
    v("min_inliers", min_inliers, "feature inliers the features need to count as tracked");
    v("refine_coarse_iterations", refine_coarse_iterations,
      "Gauss-Newton iterations on features, photometric term and prior before ICP joins (ICP alone "
      "holds the pose where it starts along directions the geometry leaves free)");
    v("refine_iterations", refine_iterations,
      "Gauss-Newton iterations of the pose refinement with every term");
    v("feature_sigma_px", feature_sigma_px,
      "px; reprojection noise of a feature at pyramid level 0");
    v("dense_stride", dense_stride,
      "point-to-plane ICP uses every n-th pixel of the half-resolution depth");
    v("icp_max_distance", icp_max_distance,
      "m; an ICP pair farther apart than this is no correspondence");
    v("icp_weight", icp_weight,
      "weight of the ICP term against the features (its points are many and their errors "
      "correlated)");
    v("photometric_weight", photometric_weight,
      "weight of the photometric term (0: off); it carries textured surfaces without corners, e.g. "
      "mottled plaster");
    v("photometric_sigma", photometric_sigma, "grey levels; noise of a photometric residual");
    v("photometric_min_gradient", photometric_min_gradient,
      "grey levels per half-resolution pixel; weaker keyframe pixels are not used");
    v("photometric_per_cell", photometric_per_cell,
      "keyframe pixels used per 8 x 8 cell of the half-resolution image, strongest gradient first");
    v("depth_sigma_a", depth_sigma_a, "m; depth noise sigma(z) = a + b z^2 ...");
    v("depth_sigma_b", depth_sigma_b, "1/m; ... (Kinect v1-like)");
    v("prior_translation_sigma", prior_translation_sigma,
      "m; weak constant-velocity prior, which only decides directions that neither features nor "
      "geometry fix");
    v("prior_rotation_sigma_deg", prior_rotation_sigma_deg, "deg; ... its rotation part");
    v("dense_min_inlier_ratio", dense_min_inlier_ratio,
      "geometry counts as tracked when this fraction of the dense points has a correspondence, at "
      "the start and at the end");
    v("dense_min_points", dense_min_points, "... and at least this many");
    v("keyframe_translation", keyframe_translation,
      "m; a new keyframe after this much motion since the last (the mapper's rule, "
      "mapping.keyframe_translation) ...");
    v("keyframe_rotation_deg", keyframe_rotation_deg,
      "deg; ... or this much rotation (mapping.keyframe_rotation_deg) ...");
    v("keyframe_min_tracked_ratio", keyframe_min_tracked_ratio,
      "... or when fewer than this fraction of the last keyframe's dense points still overlap the "
      "view");
    v("ba_window", ba_window,
      "keyframes the local bundle adjustment moves (the oldest of them is held fixed)");
    v("ba_iterations", ba_iterations,
      "Levenberg-Marquardt iterations of a local bundle adjustment (0: no back end)");
    v("ba_async", ba_async,
      "run the bundle adjustment in a worker thread; the result is the same either way");
    v("odometry_information_scale", odometry_information_scale,
      "scales the dense odometry factor between consecutive keyframes in the bundle adjustment");
    v("structure_factors", structure_factors,
      "the mapper's walls, grounds and doors join the bundle adjustment as plane landmarks "
      "(docs/tracking.md; lintel map --no-structure-factors for the ablation)");
    v("structure_max_points", structure_max_points,
      "the independent points a keyframe's plane fit counts for at most (its information)");
    v("structure_min_sigma", structure_min_sigma,
      "m; a plane fit's point noise is taken as at least this");
    v("structure_anchor_keyframes", structure_anchor_keyframes,
      "older keyframes (the first that saw it) that hold each plane of an adjustment in place");
    v("door_angle_sigma_deg", door_angle_sigma_deg,
      "deg; sigma of a closed door's normal against its wall's (equation 1's tau_theta)");
    v("door_offset_sigma", door_offset_sigma,
      "m; sigma of a closed door's offset against its wall's (equation 1's tau_d)");
    v("remap_refined", remap_refined,
      "lintel map on the tracker maps its keyframes again at the back end's refined poses when "
      "the walk ends, and writes the refined trajectory (the map follows the optimised poses)");
    v("loop_closure", loop_closure,
      "close loops: a keyframe that sees an old one again (near it; its ORB features matched to "
      "the old keyframe's points, guided by the tracked pose, and verified by PnP) joins it in a "
      "pose graph of the whole segment, solved in a worker thread (lintel map --no-loop-closure "
      "for the ablation)");
    v("loop_min_keyframe_gap", loop_min_keyframe_gap,
      "keyframes between an old keyframe and a new one before they can close a loop");
    v("loop_search_radius", loop_search_radius,
      "m; old keyframes within this distance of the new one (as tracked) are loop candidates ...");
    v("loop_search_angle_deg", loop_search_angle_deg,
      "deg; ... when their viewing directions are within this angle");
    v("loop_candidates", loop_candidates, "candidates (nearest first) a keyframe tries");
    v("loop_min_inliers", loop_min_inliers,
      "matched ORB features, PnP inliers and refined inliers a loop needs");
    v("loop_max_correction", loop_max_correction,
      "m; a loop that would move the new keyframe farther than this is rejected (aliasing) ...");
    v("loop_max_correction_deg", loop_max_correction_deg, "deg; ... or turn it more than this");
    v("loop_cooldown_keyframes", loop_cooldown_keyframes,
      "keyframes after a closed loop before the next is searched for");
    v("loop_apply_after_keyframes", loop_apply_after_keyframes,
      "the pose graph's solution lands this many keyframes after it started (the same keyframe "
      "whatever the timing: determinism; tracking waits only if it is not done by then)");
    v("loop_chain_translation_sigma", loop_chain_translation_sigma,
      "m; sigma of each consecutive keyframe pair's relative pose in the pose graph (the "
      "tracker's drift per keyframe) ...");
    v("loop_chain_rotation_sigma_deg", loop_chain_rotation_sigma_deg, "deg; ... and rotation");
    v("max_speed", max_speed, "m/s; faster apparent motion is implausible (a jump)");
    v("max_angular_speed_deg", max_angular_speed_deg, "deg/s; ... or faster rotation");
    v("reloc_candidates", reloc_candidates,
      "keyframes (most similar thumbnails first) a relocalisation tries");
    v("reloc_min_inliers", reloc_min_inliers, "PnP inliers a relocalisation needs");
    v("reinit_after_lost", reinit_after_lost,
      "lost frames after which the tracker starts a new map segment at the last pose");
    v("min_depth_fraction", min_depth_fraction,
      "a frame with less valid depth than this fraction of its pixels is a frame without depth");
    v("black_max_level", black_max_level,
      "8-bit levels; colour whose 99th percentile is below this is black");
    v("depth_scale_tolerance", depth_scale_tolerance,
      "a frame whose depth differs from the map's by more than this factor (consistently) has its "
      "depth ignored");
    v("max_warnings_per_kind", max_warnings_per_kind,
      "warnings logged per bad-input kind; later events are only counted");
  }
};

}  // namespace lintel::tracking
