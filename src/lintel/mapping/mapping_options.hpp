#pragma once
#include <string>

#include "lintel/core/error.hpp"

namespace lintel::mapping {

/// Keyframes, walls, grounds and doors (config section `mapping`).
struct MappingOptions {
  double keyframe_translation = 0.10;
  double keyframe_rotation_deg = 10.0;
  std::string gravity_prior = "auto";
  double vertical_tolerance_deg = 15.0;
  double wall_angle_deg = 10.0;
  double wall_offset = 0.15;
  double wall_gap = 1.7;
  double wall_max_thickness = 0.5;
  double support_cell = 0.05;
  double door_tau_theta_deg = 10.0;
  double door_tau_d = 0.10;
  double door_association_distance = 0.5;
  double door_host_distance = 0.45;
  double door_min_width = 0.4;
  double door_min_height = 1.0;
  int door_min_keyframes = 2;
  int wall_min_keyframes = 3;
  double wall_off_axis_deg = 15.0;
  double wall_off_axis_min_fill = 0.5;
  double wall_off_axis_min_area = 1.5;
  double furniture_min_height = 0.4;
  double furniture_max_height = 1.3;
  double furniture_front_depth = 1.0;
  double wall_top_band = 0.5;
  double wall_top_see_through = 0.1;
  double wall_min_length = 0.35;
  double tall_furniture_max_height = 2.2;
  // Doors on the geometric path (door_cues.hpp).
  std::string door_cues = "both";
  bool door_open_leaves = false;
  double door_cue_min_recess = 0.02;
  double door_cue_max_recess = 0.12;
  double door_cue_chroma = 0.04;
  double door_cue_brightness = 1.6;
  double door_cue_max_range = 4.0;
  int door_cue_stride = 0;
  double door_leaf_min_width = 0.6;
  double door_leaf_max_width = 1.3;
  double door_leaf_min_height = 1.8;
  double door_leaf_max_height = 2.5;
  double door_leaf_floor_gap = 0.15;

  void validate() const {
    if (!(keyframe_translation > 0) || !(keyframe_rotation_deg > 0)) {
      throw ConfigError("mapping.keyframe_translation and keyframe_rotation_deg must be positive");
    }
    static const char* kPriors[] = {"auto", "+x", "-x", "+y", "-y", "+z", "-z"};
    bool known = false;
    for (const char* p : kPriors) known |= gravity_prior == p;
    if (!known) {
      throw ConfigError("mapping.gravity_prior must be one of auto +x -x +y -y +z -z, got '" +
                        gravity_prior + "'");
    }
    if (!(support_cell > 0) || !(wall_offset > 0) || !(wall_gap >= 0) || !(door_tau_d > 0) ||
        !(wall_max_thickness > 0)) {
      throw ConfigError("mapping distances must be positive");
    }
    if (door_min_keyframes < 1 || wall_min_keyframes < 1) {
      throw ConfigError("mapping.door_min_keyframes and wall_min_keyframes must be >= 1");
    }
    if (!(wall_off_axis_deg >= 0 && wall_off_axis_deg <= 45)) {
      throw ConfigError("mapping.wall_off_axis_deg must be in [0, 45]");
    }
    if (!(wall_off_axis_min_fill >= 0 && wall_off_axis_min_fill <= 1) ||
        !(wall_off_axis_min_area >= 0)) {
      throw ConfigError(
          "mapping.wall_off_axis_min_fill must be in [0, 1] and wall_off_axis_min_area >= 0");
    }
    if (!(furniture_min_height >= 0) || !(furniture_max_height > furniture_min_height) ||
        !(furniture_front_depth > 0)) {
      throw ConfigError(
          "mapping.furniture_min_height must be >= 0, below furniture_max_height, and "
          "furniture_front_depth positive");
    }
    if (!(wall_top_band > 0) || !(wall_top_see_through > 0 && wall_top_see_through <= 1)) {
      throw ConfigError(
          "mapping.wall_top_band must be positive and wall_top_see_through in (0, 1]");
    }
    if (!(wall_min_length >= 0) || !(tall_furniture_max_height >= 0)) {
      throw ConfigError("mapping.wall_min_length and tall_furniture_max_height must be >= 0");
    }
    validateDoorCues();
  }
  void validateDoorCues() const {
    if (door_cues != "both" && door_cues != "depth" && door_cues != "colour" &&
        door_cues != "off") {
      throw ConfigError("mapping.door_cues must be one of both depth colour off, got '" +
                        door_cues + "'");
    }
    if (!(door_cue_min_recess > 0) || !(door_cue_max_recess > door_cue_min_recess) ||
        !(door_cue_max_recess <= 0.5)) {
      throw ConfigError(
          "mapping.door_cue_min_recess must be positive and below door_cue_max_recess (<= 0.5 m)");
    }
    if (!(door_cue_chroma > 0) || !(door_cue_brightness > 1)) {
      throw ConfigError("mapping.door_cue_chroma must be positive and door_cue_brightness > 1");
    }
    if (!(door_cue_max_range > 0) || door_cue_stride < 0 || door_cue_stride > 64) {
      throw ConfigError(
          "mapping.door_cue_max_range must be positive and door_cue_stride in [0, 64]");
    }
    if (!(door_leaf_min_width > 0) || !(door_leaf_max_width > door_leaf_min_width) ||
        !(door_leaf_min_height > 0) || !(door_leaf_max_height > door_leaf_min_height) ||
        !(door_leaf_max_width <= 5) || !(door_leaf_max_height <= 5) ||
        !(door_leaf_floor_gap >= 0 && door_leaf_floor_gap <= 1)) {
      throw ConfigError(
          "mapping.door_leaf_min_width/height must be positive and below their max (at most "
          "5 m), door_leaf_floor_gap in [0, 1] m");
    }
  }
  template <typename V>
  void visit(V&& v) {
    v("keyframe_translation", keyframe_translation,
      "m; a frame becomes a keyframe after this much motion");
    v("keyframe_rotation_deg", keyframe_rotation_deg, "deg; ... or after this much rotation");
    v("gravity_prior", gravity_prior,
      "world up until the ground is seen: auto (from the data: the camera held upright, then the "
      "planes and the ground), or an axis +x -x +y -y +z -z that you know; only a given axis that "
      "the ground contradicts is warned about");
    v("vertical_tolerance_deg", vertical_tolerance_deg,
      "deg; walls and doors are planes within this of vertical, grounds within this of horizontal");
    v("wall_angle_deg", wall_angle_deg,
      "deg; an observed plane joins a map wall within this angle ...");
    v("wall_offset", wall_offset, "m; ... and this distance (at the observation's centroid) ...");
    v("wall_gap", wall_gap,
      "m; ... when its extent along the wall overlaps the wall's or leaves a gap narrower than "
      "this (a doorway or archway: up to 1.6 m); farther apart, collinear walls stay separate");
    v("wall_max_thickness", wall_max_thickness,
      "m; a plane facing away from a wall's face and behind it by up to this is the wall's other "
      "face (real walls are 0.1-0.5 m thick), and a door leaf parallel to a wall seen from one side "
      "only, standing back from its face by up to this, is closed in it");
    v("support_cell", support_cell,
      "m; cell of the bounded-memory support grid of each wall, ground and door");
    v("door_tau_theta_deg", door_tau_theta_deg,
      "deg; a door is closed when its normal is within this of its wall's ...");
    v("door_tau_d", door_tau_d, "m; ... and its offset within this of the wall's (eq. 1)");
    v("door_association_distance", door_association_distance,
      "m; an observed door joins a map door on the same wall within this distance");
    v("door_host_distance", door_host_distance,
      "m; a door edge must lie this close to a wall plane, and along it within 0.3 m of the wall's "
      "extent (when no wall has it so, within wall_gap of its end: the stretch on the hinge's side "
      "unmapped), for the wall to host the door; a door with no reported host is not reported");
    v("door_min_width", door_min_width, "m; narrower doors are not reported");
    v("door_min_height", door_min_height, "m; lower doors are not reported");
    v("door_min_keyframes", door_min_keyframes,
      "keyframes that must observe a door before it is reported");
    v("wall_min_keyframes", wall_min_keyframes,
      "keyframes that must observe a wall before it is reported");
    v("wall_off_axis_deg", wall_off_axis_deg,
      "deg; a wall more than this off the building's dominant directions (modulo a right angle) "
      "...");
    v("wall_off_axis_min_fill", wall_off_axis_min_fill,
      "... is reported only when this share of its extent has support ...");
    v("wall_off_axis_min_area", wall_off_axis_min_area,
      "m^2; ... and its extent is at least this large (planes fitted across several surfaces are "
      "off-axis and sparse)");
    v("furniture_min_height", furniture_min_height, "m; a horizontal plane between this ...");
    v("furniture_max_height", furniture_max_height,
      "m; ... and this height above a better-supported floor is the top of furniture, not a "
      "ground; a vertical plane ending below this height above its floor ...");
    v("furniture_front_depth", furniture_front_depth,
      "m; ... within this distance in front of a taller parallel wall is the front of furniture (a "
      "cabinet, a counter), not a wall");
    v("wall_top_band", wall_top_band,
      "m; on the geometric path (no labels), the band just above a wall's top edge (and just below "
      "its bottom edge when that is more than 0.3 m above its floor) in which ...");
    v("wall_top_see_through", wall_top_see_through,
      "... rays that went on past the wall's line to a surface beyond, over at least this share of "
      "the band along the wall's length, show that the plane ends there (the front or side of "
      "furniture) or floats (a desk panel, a wall cabinet): not a wall (labelled walls are "
      "trusted)");
    v("wall_min_length", wall_min_length,
      "m; on the geometric path, shorter vertical planes are not walls (posts, legs, the narrow "
      "sides of furniture)");
    v("tall_furniture_max_height", tall_furniture_max_height,
      "m; on the geometric path, a vertical plane ending below this height above its floor and at "
      "least 0.3 m below a wall it stands in front of (within furniture_front_depth) or abuts at "
      "right angles (when at most furniture_front_depth long) is the front or side of tall "
      "furniture (a shelf, a wardrobe)");
    v("door_cues", door_cues,
      "which cues find doors on the geometric path (no labels): both (a leaf recessed in its "
      "wall or of another colour, reported when a second cue agrees: its colour, recess, casing "
      "or handle), depth or colour (that cue alone finds and reports doors: the ablation), off");
    v("door_open_leaves", door_open_leaves,
      "on the geometric path, name door a door-sized plane hinged at a wall at an angle (an open "
      "leaf; docs/doors.md). Off by default: on fresh simulated walks it added more false doors "
      "and passages than open doors (docs/benchmarks.md, \"Doors without labels\")");
    v("door_cue_min_recess", door_cue_min_recess,
      "m; a closed leaf stands back from its wall's face by at least this ...");
    v("door_cue_max_recess", door_cue_max_recess,
      "m; ... and at most this (deeper is an opening or a niche behind the wall)");
    v("door_cue_chroma", door_cue_chroma,
      "a leaf's colour differs from its wall's when their chromaticities (r, g of r+g+b = 1) "
      "are this far apart ...");
    v("door_cue_brightness", door_cue_brightness,
      "... or one is this many times brighter than the other");
    v("door_cue_max_range", door_cue_max_range,
      "m; pixels farther than this are too noisy to show a recess of a few cm");
    v("door_cue_stride", door_cue_stride,
      "px; every stride-th pixel of each row and column; 0: from the focal length, a sample "
      "every 1.25 cm at 2 m (every 3rd pixel at 525 px), so that a 5 cm cell holds several "
      "samples out to door_cue_max_range");
    v("door_leaf_min_width", door_leaf_min_width,
      "m; a door found by the cues is reported when it is this wide ...");
    v("door_leaf_max_width", door_leaf_max_width, "m; ... at most this wide ...");
    v("door_leaf_min_height", door_leaf_min_height, "m; ... this high ...");
    v("door_leaf_max_height", door_leaf_max_height, "m; ... at most this high ...");
    v("door_leaf_floor_gap", door_leaf_floor_gap, "m; ... and its bottom this close to the floor");
  }
};

}  // namespace lintel::mapping
