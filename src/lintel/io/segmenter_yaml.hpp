#pragma once
// A segmenter file names a semantic-segmentation model (ONNX) and says how to feed it and how to
// read its output (docs/segmentation.md):
//   model: deeplabv3_ade20k.onnx      # relative to this file
//   input_width: 512
//   input_height: 512
//   channel_order: RGB                # what the model's first input channel is
//   mean: [123.675, 116.28, 103.53]   # subtracted from 0..255 values, in the model's channel order
//   scale: [0.01712, 0.01751, 0.01743] # then multiplied (one number or one per channel)
//   output_layout: nchw               # class scores 1 x C x H x W (or nhwc: 1 x H x W x C)
//   num_classes: 150
//   class_names: [wall, building, ...] # optional: lets `classes` use names
//   classes: {0: wall, 3: floor, door: door}
// Model classes that `classes` does not name are `other`.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "lintel/core/semantic.hpp"

namespace lintel::io {

/// Where the model's class scores lie in its output tensor.
enum class ScoreLayout { kNchw, kNhwc };

struct SegmenterSpec {
  std::filesystem::path file;   ///< the YAML it was read from, for messages
  std::filesystem::path model;  ///< the ONNX file (resolved against the YAML's folder)
  int input_width = 0, input_height = 0;
  bool rgb = true;  ///< the model's channels are R, G, B (else B, G, R as OpenCV stores images)
  std::array<double, 3> mean{0, 0, 0};   ///< per model channel, subtracted from 0..255
  std::array<double, 3> scale{1, 1, 1};  ///< per model channel, multiplied after the mean
  ScoreLayout layout = ScoreLayout::kNchw;
  int num_classes = 0;
  /// Lintel's class of each model class (size num_classes; unnamed ones are kOther).
  std::vector<SemanticClass> classes;
};

/// Reads a segmenter YAML. A missing or unknown key, a value of the wrong type or range, a class
/// that is neither an index below num_classes nor in class_names, and an unknown Lintel class
/// are ConfigErrors naming file, line and key; a missing model file is an IoError naming it.
SegmenterSpec readSegmenterYaml(const std::filesystem::path& file);

}  // namespace lintel::io
