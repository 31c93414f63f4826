// The segmenter on the tiny ONNX models of tests/data/segmenter/make_models.py: a 1x1
// convolution whose class k scores colour channel k, so the labels of a known image are exact.
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/segmenter_yaml.hpp"
#include "lintel/perception/segmenter.hpp"

namespace lintel::perception {
namespace {

namespace fs = std::filesystem;

fs::path modelDir() { return test::fixtureDir() / "segmenter"; }

// 64 x 48, four quadrants: red, green (top), blue, black (bottom); OpenCV's BGR order.
cv::Mat quadrantImage() {
  cv::Mat bgr(48, 64, CV_8UC3, cv::Scalar(0, 0, 0));
  bgr(cv::Rect(0, 0, 32, 24)).setTo(cv::Scalar(0, 0, 255));
  bgr(cv::Rect(32, 0, 32, 24)).setTo(cv::Scalar(0, 255, 0));
  bgr(cv::Rect(0, 24, 32, 24)).setTo(cv::Scalar(255, 0, 0));
  return bgr;
}

// The class each quadrant should get, top-left, top-right, bottom-left, bottom-right.
cv::Mat quadrantLabels(SemanticClass tl, SemanticClass tr, SemanticClass bl, SemanticClass br) {
  cv::Mat labels(48, 64, CV_8UC1);
  labels(cv::Rect(0, 0, 32, 24)).setTo(static_cast<int>(tl));
  labels(cv::Rect(32, 0, 32, 24)).setTo(static_cast<int>(tr));
  labels(cv::Rect(0, 24, 32, 24)).setTo(static_cast<int>(bl));
  labels(cv::Rect(32, 24, 32, 24)).setTo(static_cast<int>(br));
  return labels;
}

int differingPixels(const cv::Mat& a, const cv::Mat& b) {
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.type(), b.type());
  return cv::countNonZero(a != b);
}

// The committed YAML with `model` and the keys of `replace` changed.
io::SegmenterSpec specFor(const std::string& model,
                          io::ScoreLayout layout = io::ScoreLayout::kNchw) {
  io::SegmenterSpec spec = io::readSegmenterYaml(modelDir() / "colour_classes.yaml");
  spec.model = modelDir() / model;
  spec.layout = layout;
  return spec;
}

TEST(Segmenter, LabelsAKnownImageExactly) {
  Segmenter segmenter(io::readSegmenterYaml(modelDir() / "colour_classes.yaml"));
  const cv::Mat labels = segmenter.labels(quadrantImage(), {64, 48});
  using enum SemanticClass;
  EXPECT_EQ(differingPixels(labels, quadrantLabels(kWall, kFloor, kDoor, kOther)), 0);
  EXPECT_EQ(segmenter.invocations(), 1u);  // the check run at construction is not counted
}

TEST(Segmenter, FeedsTheChannelsInTheOrderTheModelWants) {
  io::SegmenterSpec spec = specFor("colour_classes.onnx");
  spec.rgb = false;  // the model now sees blue as its first channel: red and blue swap
  Segmenter segmenter(spec);
  using enum SemanticClass;
  EXPECT_EQ(differingPixels(segmenter.labels(quadrantImage(), {64, 48}),
                            quadrantLabels(kDoor, kFloor, kWall, kOther)),
            0);
}

TEST(Segmenter, SubtractsTheMeanThenScales) {
  io::SegmenterSpec spec = specFor("colour_classes.onnx");
  // Green channel: (255 - 255) * s = 0 for green pixels; red stays 1 and wins over dark's 0.5.
  spec.mean = {0, 255, 0};
  Segmenter segmenter(spec);
  using enum SemanticClass;
  EXPECT_EQ(differingPixels(segmenter.labels(quadrantImage(), {64, 48}),
                            quadrantLabels(kWall, kOther, kDoor, kOther)),
            0);
}

TEST(Segmenter, ReadsScoresInEitherLayoutAndResizesACoarseOutputByNearestNeighbour) {
  using enum SemanticClass;
  const cv::Mat expected = quadrantLabels(kWall, kFloor, kDoor, kOther);
  Segmenter nhwc(specFor("colour_classes_nhwc.onnx", io::ScoreLayout::kNhwc));
  EXPECT_EQ(differingPixels(nhwc.labels(quadrantImage(), {64, 48}), expected), 0);
  Segmenter half(specFor("colour_classes_half.onnx"));  // 16 x 12 scores for a 64 x 48 image
  EXPECT_EQ(differingPixels(half.labels(quadrantImage(), {64, 48}), expected), 0);
  // The depth image's size, not the colour image's or the model's.
  EXPECT_EQ(half.labels(quadrantImage(), {128, 96}).size(), cv::Size(128, 96));
}

TEST(Segmenter, AModelWhoseClassCountDisagreesWithTheFileIsAnError) {
  io::SegmenterSpec spec = specFor("colour_classes.onnx");
  spec.num_classes = 5;
  spec.classes.resize(5, SemanticClass::kOther);
  test::expectErrorMentions<ConfigError>(
      [&] { Segmenter s(spec); }, {"colour_classes.yaml", "key 'num_classes' is 5",
                                   "colour_classes.onnx outputs 4 classes", "output 1x4x24x32"});
}

TEST(Segmenter, AnNchwModelReadAsNhwcIsAnError) {
  test::expectErrorMentions<ConfigError>(
      [&] { Segmenter s(specFor("colour_classes.onnx", io::ScoreLayout::kNhwc)); },
      {"colour_classes.yaml", "key 'num_classes' is 4", "outputs 32 classes",
       "output_layout nhwc"});
}

TEST(Segmenter, AFileThatIsNoOnnxModelIsAParseErrorNamingIt) {
  test::TempDir dir;
  std::ofstream(dir / "broken.onnx") << "not a model";
  io::SegmenterSpec spec = specFor("colour_classes.onnx");
  spec.model = dir / "broken.onnx";
  test::expectErrorMentions<ParseError>([&] { Segmenter s(spec); },
                                        {(dir / "broken.onnx").string(), "not an ONNX model"});
}

}  // namespace
}  // namespace lintel::perception
