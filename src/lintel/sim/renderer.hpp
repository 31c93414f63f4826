#pragma once
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "lintel/core/camera.hpp"
#include "lintel/core/pose.hpp"
#include "lintel/sim/scene.hpp"
#include "lintel/sim/sim_options.hpp"

namespace lintel::sim {

struct RenderedFrame {
  cv::Mat rgb;               ///< CV_8UC3, BGR
  cv::Mat depth;             ///< CV_32FC1, metres, 0 = no reading
  cv::Mat labels;            ///< CV_8UC1, SemanticClass
  cv::Mat instances;         ///< CV_16UC1, instance ids (scene.hpp)
  cv::Mat exact_depth;       ///< CV_32FC1, depth before the sensor model (0 = nothing / glass)
  cv::Mat incidence_cosine;  ///< CV_32FC1, |cos| of the angle between ray and surface normal
};

/// Renders RGB, depth, labels and instances of a Scene with the sensor and segmentation models.
/// Deterministic for (seed, frame index); uses all cores (TBB) within a frame.
class Renderer {
 public:
  Renderer(const Scene& scene, const CameraIntrinsics& camera, const SensorOptions& sensor,
           const SegmentationOptions& segmentation, std::uint64_t seed);

  RenderedFrame render(const Pose& T_world_cam, std::size_t frame_index) const;
  /// The same into `out`, reusing its buffers when they have the right size (no page faults).
  void render(const Pose& T_world_cam, std::size_t frame_index, RenderedFrame& out) const;

 private:
  void castRows(const Pose& T_world_cam, int row0, int row1, RenderedFrame& out) const;
  void applyDepthNoise(std::size_t frame, RenderedFrame& out) const;
  void applyColorNoise(std::size_t frame, RenderedFrame& out) const;
  void applySegmentationNoise(std::size_t frame, RenderedFrame& out) const;

  /// Standard normal quantiles at (i + 0.5) / 4096: a 12-bit uniform draw becomes a Gaussian
  /// one by lookup, which keeps the per-pixel noise cheap.
  std::vector<float> normal_quantiles_;
  float gaussianFrom12Bits(std::uint64_t bits) const { return normal_quantiles_[bits & 4095u]; }

  const Scene& scene_;
  CameraIntrinsics camera_;
  SensorOptions sensor_;
  SegmentationOptions segmentation_;
  std::uint64_t seed_;
};

}  // namespace lintel::sim
