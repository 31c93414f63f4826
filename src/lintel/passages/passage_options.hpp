#pragma once
#include "lintel/core/error.hpp"

namespace lintel::passages {

/// Passages from traversal evidence (strategy I) and geometric opening validation (strategy
/// II), and their fusion (config section `passages`; docs/passages.md explains each key).
struct PassageOptions {
  // Strategy I: the camera crossing a wall.
  double traversal_max_distance = 1.0;
  int traversal_confirm_keyframes = 3;
  double traversal_merge_distance = 1.0;
  double traversal_extent_margin = 0.05;
  double traversal_min_height = 0.2;
  double default_width = 1.5;
  double default_height = 2.0;
  // Strategy II: ray evidence on each wall's 2D grid.
  double evidence_cell = 0.05;
  int ray_pixel_stride = 4;
  double ray_min_range = 0.3;
  double ray_max_range = 4.0;
  double dark_max_incidence_deg = 70.0;
  double solid_margin = 0.08;
  double see_through_margin = 0.20;
  double occluded_margin = 0.15;
  int min_see_through_rays = 2;
  double tau_rho = 0.25;
  double opening_min_width = 0.6;
  double opening_max_width = 2.5;
  double opening_min_height = 1.8;
  double floor_contact = 0.3;
  double arch_rise = 0.15;
  double window_min_sill = 0.3;
  double window_min_size = 0.3;
  double deferred_unknown_fraction = 0.3;
  // Fusion.
  double door_distance = 0.8;

  void validate() const {
    if (!(traversal_max_distance > 0) || !(traversal_merge_distance > 0) || !(default_width > 0) ||
        !(default_height > 0) || !(evidence_cell > 0) || !(ray_max_range > ray_min_range) ||
        ray_min_range < 0 || !(dark_max_incidence_deg > 0 && dark_max_incidence_deg <= 90)) {
      throw ConfigError(
          "passages distances must be positive (ray_max_range > ray_min_range >= 0), "
          "dark_max_incidence_deg in (0, 90]");
    }
    if (traversal_confirm_keyframes < 1 || ray_pixel_stride < 1 || min_see_through_rays < 1) {
      throw ConfigError(
          "passages.traversal_confirm_keyframes, ray_pixel_stride and min_see_through_rays must be "
          ">= 1");
    }
    if (!(tau_rho >= 0 && tau_rho <= 1) ||
        !(deferred_unknown_fraction >= 0 && deferred_unknown_fraction <= 1)) {
      throw ConfigError("passages.tau_rho and deferred_unknown_fraction must lie in [0, 1]");
    }
    if (!(opening_max_width > opening_min_width) || !(opening_min_width > 0)) {
      throw ConfigError("passages.opening_max_width must exceed opening_min_width > 0");
    }
  }
  template <typename V>
  void visit(V&& v) {
    v("traversal_max_distance", traversal_max_distance,
      "m; d_max: a wall crossing counts when the camera is this close to the wall plane before and "
      "after it");
    v("traversal_confirm_keyframes", traversal_confirm_keyframes,
      "keyframes in a row that must stay on the far side before a crossing is believed (sliding "
      "window against a noisy pose)");
    v("traversal_merge_distance", traversal_merge_distance,
      "m; crossings of one wall closer than this along it are one passage");
    v("traversal_extent_margin", traversal_extent_margin,
      "m; a crossing must lie within the wall's mapped extent, give or take this");
    v("traversal_min_height", traversal_min_height,
      "m; a crossing must lie at least this high above the ground (and below the wall's top)");
    v("default_width", default_width, "m; width of a passage known from traversals alone");
    v("default_height", default_height, "m; height of a passage known from traversals alone");
    v("evidence_cell", evidence_cell,
      "m; cell of each wall's ray-evidence grid (u along the wall, v up)");
    v("ray_pixel_stride", ray_pixel_stride,
      "every n-th pixel in both directions casts an evidence ray");
    v("ray_min_range", ray_min_range,
      "m; rays meeting the wall plane nearer than this are ignored");
    v("ray_max_range", ray_max_range, "m; ... or farther than this");
    v("dark_max_incidence_deg", dark_max_incidence_deg,
      "deg; a ray with no depth counts as dark only when it meets the wall plane within this of "
      "its normal (depth sensors return nothing at grazing incidence, even from solid wall)");
    v("solid_margin", solid_margin, "m; a depth within this of the wall's faces is solid support");
    v("see_through_margin", see_through_margin,
      "m; a depth this far behind the wall's far face is see-through");
    v("occluded_margin", occluded_margin,
      "m; a depth this far in front of the wall's near face is an occluder (never an opening)");
    v("min_see_through_rays", min_see_through_rays,
      "see-through rays a cell needs before it can be part of an opening; also the direct rays "
      "(solid, see-through, dark) that outweigh any number of rays ending in front of the wall");
    v("tau_rho", tau_rho,
      "an opening cell has solid rays below this fraction of its solid + see-through rays");
    v("opening_min_width", opening_min_width, "m; narrower openings are not passages");
    v("opening_max_width", opening_max_width, "m; wider openings are not passages");
    v("opening_min_height", opening_min_height, "m; lower openings are not passages");
    v("floor_contact", floor_contact, "m; a passage's bottom lies within this of the ground");
    v("arch_rise", arch_rise,
      "m; an opening whose top rises this much from its sides to its middle is an archway");
    v("window_min_sill", window_min_sill,
      "m; an opening whose bottom is this far above the ground is a window, never a passage");
    v("window_min_size", window_min_size, "m; smaller windows are not reported");
    v("deferred_unknown_fraction", deferred_unknown_fraction,
      "an invalid opening whose border is at least this fraction unobserved or occluded is "
      "deferred, not rejected");
    v("door_distance", door_distance,
      "m; a door this close (along the wall) to a crossing or opening makes it a doorway with the "
      "door's extent");
  }
};

}  // namespace lintel::passages
