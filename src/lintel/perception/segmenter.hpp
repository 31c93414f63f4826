#pragma once
// A semantic-segmentation model run on a keyframe's colour image with OpenCV's DNN module: its
// class scores, argmax per pixel, become Lintel's classes by the segmenter file's table and are
// resized to the depth image with nearest neighbour, as a dataset's label image would be
// (docs/segmentation.md). The pipeline runs it on keyframes only: a real model costs
// hundreds of milliseconds per image on a CPU.
#include <cstddef>
#include <memory>

#include <opencv2/core/mat.hpp>

#include "lintel/io/segmenter_yaml.hpp"

namespace lintel::perception {

class Segmenter {
 public:
  /// Loads the model and runs it once on a blank input to check that its output is class scores
  /// in the spec's layout and count. Throws IoError (unreadable file), ParseError (not a model
  /// OpenCV reads) or ConfigError naming the segmenter file's key the model disagrees with.
  explicit Segmenter(io::SegmenterSpec spec);
  ~Segmenter();
  Segmenter(const Segmenter&) = delete;
  Segmenter& operator=(const Segmenter&) = delete;

  /// CV_8UC1 SemanticClass per pixel of `bgr` (CV_8UC3), resized to `size` (nearest neighbour).
  cv::Mat labels(const cv::Mat& bgr, cv::Size size);

  /// Images segmented since construction (the check run not counted).
  std::size_t invocations() const { return invocations_; }
  const io::SegmenterSpec& spec() const { return spec_; }

 private:
  cv::Mat inputBlob(const cv::Mat& bgr);
  cv::Mat forward(const cv::Mat& blob);
  void checkOutput(const cv::Mat& output) const;
  cv::Mat modelClasses(const cv::Mat& output) const;

  struct Net;
  io::SegmenterSpec spec_;
  std::unique_ptr<Net> net_;
  std::size_t invocations_ = 0;
};

}  // namespace lintel::perception
