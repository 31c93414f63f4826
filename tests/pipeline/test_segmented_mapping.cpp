// A segmenter inside the pipeline (docs/segmentation.md): it runs on keyframes only, after the
// keyframe decision and before perception, its labels win over the dataset's, and the labels
// it wrote (--save-labels) map the same as running it again.
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "../io/box_room.hpp"
#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/pipeline/map_dataset.hpp"

namespace lintel::pipeline {
namespace {

namespace fs = std::filesystem;

fs::path colourModel() { return test::fixtureDir() / "segmenter" / "colour_classes.yaml"; }

std::unique_ptr<perception::Segmenter> colourSegmenter() {
  return std::make_unique<perception::Segmenter>(io::readSegmenterYaml(colourModel()));
}

TEST(SegmentedMapping, OnlyKeyframesAreSegmented) {
  const CameraIntrinsics camera{64, 48, 60, 60, 31.5, 23.5, 5000};
  StructuralPipeline pipeline(camera, PipelineOptions{}, colourSegmenter());
  std::vector<double> segmented_at;
  pipeline.onSegmented([&](const Frame& keyframe) {
    EXPECT_EQ(keyframe.labels.size(), keyframe.depth.size());
    segmented_at.push_back(keyframe.timestamp);
  });
  // 3 cm a frame: with the 10 cm keyframe rule every fourth frame is a keyframe.
  const int frames = 20;
  for (int k = 0; k < frames; ++k) {
    Frame frame;
    frame.index = static_cast<std::size_t>(k);
    frame.timestamp = k / 30.0;
    frame.rgb = cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 0, 255));
    frame.depth = cv::Mat(48, 64, CV_32FC1, cv::Scalar(2.0));
    Pose T_world_cam = Pose::Identity();
    T_world_cam.translation().x() = 0.03 * k;
    pipeline.addFrame(frame, T_world_cam);
  }
  ASSERT_EQ(pipeline.keyframes().size(), 5u);
  EXPECT_EQ(pipeline.segmenter()->invocations(), 5u);
  ASSERT_EQ(segmented_at.size(), 5u);
  for (std::size_t i = 0; i < segmented_at.size(); ++i)
    EXPECT_EQ(segmented_at[i], pipeline.keyframes()[i].timestamp);
  for (const PipelineTiming& t : pipeline.timings()) EXPECT_GT(t.segmentation, 0.0);
}

std::string graphJson(const MapDatasetResult& r) {
  test::TempDir dir;
  io::writeSceneGraph(dir / "g.json", r.graph);
  std::ifstream in(dir / "g.json");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(SegmentedMapping, SavedLabelsMapAsTheSegmenterDoes) {
  test::TempDir dir;
  test::BoxRoomOptions room;
  room.frames = 40;  // a 10 degree keyframe rule on a 0.95 degree turn per frame: 4 keyframes
  test::writeBoxRoomSequence(dir / "room", room);
  const auto seq = io::openDataset(dir / "room", io::DatasetOptions{});
  ASSERT_TRUE(seq->hasLabels());  // the box room's own labels: the segmenter's win
  MapDatasetOptions options;
  options.segmenter_file = colourModel();
  options.save_labels_dir = dir / "saved";
  const MapDatasetResult segmented = mapDataset(*seq, Config{}, options);
  const std::size_t keyframes = segmented.graph.keyframes.size();
  ASSERT_GE(keyframes, 3u);
  EXPECT_EQ(segmented.pipeline->segmenter()->invocations(), keyframes);
  EXPECT_EQ(segmented.report.path, "semantic");
  EXPECT_TRUE(segmented.report.per_keyframe.count("segmentation"));

  // The saved folder as --labels: keyframes have the segmenter's labels, other frames none.
  io::DatasetOverrides overrides;
  overrides.labels_dir = dir / "saved";
  const auto reread = io::openDataset(dir / "room", io::DatasetOptions{}, overrides);
  auto again = colourSegmenter();
  std::size_t labelled = 0;
  for (std::size_t i = 0; i < reread->size(); ++i) {
    const Frame frame = reread->read(i);
    if (!frame.hasLabels()) continue;
    ++labelled;
    EXPECT_EQ(cv::countNonZero(frame.labels != again->labels(frame.rgb, frame.depth.size())), 0)
        << frame.name;
  }
  EXPECT_EQ(labelled, keyframes);
  const MapDatasetResult reused = mapDataset(*reread, Config{});
  EXPECT_EQ(reused.report.path, "semantic");
  EXPECT_EQ(graphJson(reused), graphJson(segmented));
  // And they are not the dataset's own labels: those map differently.
  EXPECT_NE(graphJson(mapDataset(*seq, Config{})), graphJson(segmented));
}

TEST(SegmentedMapping, SaveLabelsWithoutASegmenterAndASegmenterWithLabelsOffAreErrors) {
  test::TempDir dir;
  test::BoxRoomOptions room;
  room.frames = 2;
  test::writeBoxRoomSequence(dir / "room", room);
  const auto seq = io::openDataset(dir / "room", io::DatasetOptions{});
  MapDatasetOptions save_only;
  save_only.save_labels_dir = dir / "saved";
  test::expectErrorMentions<ConfigError>([&] { mapDataset(*seq, Config{}, save_only); },
                                         {"--save-labels needs --segmenter"});
  Config off;
  off.perception.labels = "off";
  MapDatasetOptions with_segmenter;
  with_segmenter.segmenter_file = colourModel();
  test::expectErrorMentions<ConfigError>([&] { mapDataset(*seq, off, with_segmenter); },
                                         {colourModel().string(), "perception.labels 'off'"});
}

}  // namespace
}  // namespace lintel::pipeline
