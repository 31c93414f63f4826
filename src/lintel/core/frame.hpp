#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "lintel/core/pose.hpp"

namespace lintel {

/// One RGB-D frame as read from a sequence.
struct Frame {
  std::size_t index = 0;   ///< position in its sequence
  double timestamp = 0.0;  ///< seconds
  std::string name;        ///< a short name for messages (the colour file's stem)
  cv::Mat rgb;             ///< CV_8UC3, OpenCV's BGR channel order
  cv::Mat depth;           ///< CV_32FC1, metres; 0 marks an invalid pixel
  cv::Mat labels;          ///< CV_8UC1 SemanticClass per pixel, or empty when not available
  cv::Mat instances;       ///< CV_16UC1 instance id per pixel (0 = none), or empty
  std::optional<Pose> T_world_cam;  ///< camera-to-world pose, when the sequence has one

  bool hasLabels() const { return !labels.empty(); }
  /// Number of pixels with valid (non-zero, finite) depth.
  std::size_t validDepthCount() const;
};

/// A frame selected for mapping, with the pose it is mapped at.
struct Keyframe {
  std::size_t id = 0;  ///< keyframe index (k<id> in the scene graph)
  Frame frame;
  Pose T_world_cam = Pose::Identity();
};

}  // namespace lintel
