#pragma once
#include <string>

#include "lintel/core/error.hpp"

namespace lintel::perception {

/// Per-keyframe point extraction and plane fitting (config section `perception`).
struct PerceptionOptions {
  std::string labels = "auto";
  int pixel_stride = 2;
  double min_range = 0.2;
  double max_range = 4.0;
  double voxel_size = 0.04;
  double ransac_epsilon = 0.02;
  double ransac_epsilon_per_m2 = 0.004;
  int ransac_max_iterations = 200;
  int min_plane_points = 80;
  int min_door_points = 40;
  int max_planes_per_class = 6;
  double cluster_cell = 0.1;
  double min_cluster_extent = 0.3;

  void validate() const {
    if (labels != "auto" && labels != "required" && labels != "off") {
      throw ConfigError("perception.labels must be auto, required or off, got '" + labels + "'");
    }
    if (pixel_stride < 1) throw ConfigError("perception.pixel_stride must be >= 1");
    if (!(min_range >= 0 && max_range > min_range)) {
      throw ConfigError("perception.max_range must exceed perception.min_range");
    }
    if (!(voxel_size > 0) || !(ransac_epsilon > 0) || ransac_epsilon_per_m2 < 0 ||
        !(cluster_cell > 0)) {
      throw ConfigError("perception.voxel_size, ransac_epsilon and cluster_cell must be positive");
    }
    if (ransac_max_iterations < 1 || min_plane_points < 3 || min_door_points < 3 ||
        max_planes_per_class < 1) {
      throw ConfigError("perception counts must be positive (min points >= 3)");
    }
  }
  template <typename V>
  void visit(V&& v) {
    v("labels", labels,
      "auto: semantic path when the dataset has labels, geometric path otherwise; required: error "
      "without labels; off: geometric path always");
    v("pixel_stride", pixel_stride, "use every n-th pixel in both directions before downsampling");
    v("min_range", min_range, "m; points nearer than this are dropped (range filter)");
    v("max_range", max_range, "m; points farther than this are dropped (range filter)");
    v("voxel_size", voxel_size, "m; voxel-grid downsampling of each semantic subset");
    v("ransac_epsilon", ransac_epsilon, "m; RANSAC inlier threshold at the camera ...");
    v("ransac_epsilon_per_m2", ransac_epsilon_per_m2,
      "1/m; ... growing with the square of the range r: epsilon + k r^2, as depth noise and "
      "disparity steps do (Kinect v1: 5 cm steps at 4 m)");
    v("ransac_max_iterations", ransac_max_iterations,
      "RANSAC iterations at most (adaptive, 99% confidence)");
    v("min_plane_points", min_plane_points, "downsampled points a wall or floor plane needs");
    v("min_door_points", min_door_points, "downsampled points a door plane needs");
    v("max_planes_per_class", max_planes_per_class,
      "planes peeled off each semantic subset at most");
    v("cluster_cell", cluster_cell,
      "m; grid cell that splits a plane's inliers into separate clusters");
    v("min_cluster_extent", min_cluster_extent,
      "m; a cluster narrower than this in either direction is dropped (strips where a plane grazes "
      "others)");
  }
};

}  // namespace lintel::perception
