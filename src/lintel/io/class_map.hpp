#pragma once
// A class map tells which label value of a segmenter's label images means which Lintel class.
// YAML, one entry per label value (docs/datasets.md):
//   0: other
//   1: wall
//   12: door
// Label values that the map does not name are `other`.
#include <array>
#include <cstdint>
#include <filesystem>

#include <opencv2/core/mat.hpp>

#include "lintel/core/semantic.hpp"

namespace lintel::io {

class ClassMap {
 public:
  /// Maps nothing: every label is `other`.
  ClassMap();
  /// Lintel's own label values: value i is SemanticClass i (the simulator writes these).
  static ClassMap identity();

  void set(std::uint16_t label, SemanticClass c) { lut_[label] = c; }
  SemanticClass classOf(std::uint16_t label) const { return lut_[label]; }
  /// Maps a CV_16U label image to a CV_8U image of SemanticClass values.
  cv::Mat apply(const cv::Mat& labels16) const;

 private:
  std::array<SemanticClass, 65536> lut_;
};

/// Reads a class-map YAML; unknown class names and bad label values are ConfigErrors naming
/// file, line and key.
ClassMap readClassMap(const std::filesystem::path& file);

/// Writes Lintel's identity class map.
void writeIdentityClassMap(const std::filesystem::path& file);

}  // namespace lintel::io
