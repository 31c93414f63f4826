#pragma once
// Options of the simulator: camera, walk, sensor noise and segmentation imperfection. Each is a
// config section (docs/config.md); `lintel simulate --no-noise` turns the sensor terms off.
#include <string>

#include "lintel/core/camera.hpp"
#include "lintel/core/error.hpp"

namespace lintel::sim {

struct CameraOptions {
  int width = 640;
  int height = 480;
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
  double fps = 30.0;

  void validate() const {
    if (width < 8 || height < 8) throw ConfigError("camera.width and camera.height must be >= 8");
    if (!(fx > 0) || !(fy > 0)) throw ConfigError("camera.fx and camera.fy must be positive");
    if (!(fps > 0)) throw ConfigError("camera.fps must be positive");
    // The camera must be one that could exist, by the rule for datasets' intrinsics: a principal
    // point at 1e308 aborted the ray caster inside Embree, and fps 1e9 made a walk that never ends.
    CameraIntrinsics k;
    k.width = width, k.height = height, k.fx = fx, k.fy = fy, k.cx = cx, k.cy = cy;
    const std::string problem = k.implausibility();
    if (!problem.empty()) throw ConfigError("camera: not a camera that could exist: " + problem);
    if (fps > 1000.0) throw ConfigError("camera.fps must be at most 1000");
  }
  template <typename V>
  void visit(V&& v) {
    v("width", width, "pixels");
    v("height", height, "pixels");
    v("fx", fx, "focal length, pixels");
    v("fy", fy, "focal length, pixels");
    v("cx", cx, "principal point, pixels");
    v("cy", cy, "principal point, pixels");
    v("fps", fps, "Hz; frames per second of the rendered walk");
  }
};

struct WalkOptions {
  double duration = 0.0;
  double speed = 0.8;
  double camera_height = 1.4;
  double turn_rate_deg = 90.0;
  double yaw_sway_deg = 4.0;
  double pitch_sway_deg = 3.0;
  double pitch_down_deg = 8.0;

  void validate() const {
    if (duration < 0) throw ConfigError("walk.duration must be >= 0");
    if (!(speed >= 0.3 && speed <= 1.0))
      throw ConfigError("walk.speed must be within 0.3..1.0 m/s");
    if (!(camera_height >= 1.2 && camera_height <= 1.6)) {
      throw ConfigError("walk.camera_height must be within 1.2..1.6 m");
    }
    if (!(turn_rate_deg > 0)) throw ConfigError("walk.turn_rate_deg must be positive");
  }
  template <typename V>
  void visit(V&& v) {
    v("duration", duration, "s; length of the walk, 0 = the whole tour of the building");
    v("speed", speed, "m/s; cruise walking speed (0.3..1.0), reached after a 0.5 s ramp");
    v("camera_height", camera_height, "m above the floor (1.2..1.6), with a small walking bob");
    v("turn_rate_deg", turn_rate_deg, "deg/s; fastest turn in place");
    v("yaw_sway_deg", yaw_sway_deg, "deg; amplitude of the natural yaw sway");
    v("pitch_sway_deg", pitch_sway_deg, "deg; amplitude of the pitch sway");
    v("pitch_down_deg", pitch_down_deg, "deg; mean downward tilt, so the floor is in view");
  }
};

/// Kinect v1-like depth and colour noise (Nguyen, Izadi, Lovell 2012).
struct SensorOptions {
  bool enabled = true;
  double axial_a = 0.0012;
  double axial_b = 0.0019;
  double axial_z0 = 0.4;
  double lateral_sigma_px = 0.8;
  double baseline = 0.075;
  double disparity_step_px = 0.125;
  double min_depth = 0.4;
  double max_depth = 4.5;
  double grazing_angle_deg = 75.0;
  double edge_jump = 0.08;
  double edge_dropout = 0.5;
  double rgb_sigma = 3.0;

  void validate() const {
    if (axial_a < 0 || axial_b < 0 || lateral_sigma_px < 0 || rgb_sigma < 0) {
      throw ConfigError("sensor noise terms must be >= 0");
    }
    if (!(min_depth >= 0 && max_depth > min_depth))
      throw ConfigError("sensor.max_depth must exceed sensor.min_depth");
    if (!(edge_dropout >= 0 && edge_dropout <= 1))
      throw ConfigError("sensor.edge_dropout must be within 0..1");
  }
  template <typename V>
  void visit(V&& v) {
    v("enabled", enabled, "all sensor terms on (false = exact depth, as --no-noise)");
    v("axial_a", axial_a, "m; axial noise sigma_z(z) = a + b (z - z0)^2");
    v("axial_b", axial_b, "1/m; see axial_a");
    v("axial_z0", axial_z0, "m; see axial_a");
    v("lateral_sigma_px", lateral_sigma_px,
      "px; lateral noise: each pixel reads depth from a neighbour this far (Gaussian)");
    v("baseline", baseline, "m; projector-camera baseline for disparity quantisation");
    v("disparity_step_px", disparity_step_px,
      "px; disparity quantisation step (Kinect: 1/8), 0 = off");
    v("min_depth", min_depth, "m; no depth nearer than this");
    v("max_depth", max_depth, "m; no depth farther than this");
    v("grazing_angle_deg", grazing_angle_deg,
      "deg; no depth where the ray meets the surface more obliquely");
    v("edge_jump", edge_jump,
      "m; a depth step to a neighbour larger than this marks a discontinuity");
    v("edge_dropout", edge_dropout,
      "probability that a pixel on a depth discontinuity has no depth");
    v("rgb_sigma", rgb_sigma, "colour noise sigma, in 8-bit levels");
  }
};

/// Imperfect semantic segmentation, for robustness runs (off by default).
struct SegmentationOptions {
  bool enabled = false;
  int erosion_px = 2;
  int blobs_per_frame = 2;
  double blob_radius_px = 12.0;
  double door_miss_rate = 0.15;

  void validate() const {
    if (erosion_px < 0 || blobs_per_frame < 0 || blob_radius_px < 0) {
      throw ConfigError("segmentation values must be >= 0");
    }
    if (!(door_miss_rate >= 0 && door_miss_rate <= 1)) {
      throw ConfigError("segmentation.door_miss_rate must be within 0..1");
    }
  }
  template <typename V>
  void visit(V&& v) {
    v("enabled", enabled, "apply the imperfection model to the label images");
    v("erosion_px", erosion_px, "px; labels within this distance of a class boundary become other");
    v("blobs_per_frame", blobs_per_frame, "random discs of a wrong class per frame");
    v("blob_radius_px", blob_radius_px, "px; mean radius of those discs");
    v("door_miss_rate", door_miss_rate, "probability that a door is labelled wall in a frame");
  }
};

}  // namespace lintel::sim
