// Every kind of bad input gets one clear error naming the file (and line) or key.
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "lintel/core/error.hpp"
#include "lintel/io/camera_yaml.hpp"
#include "lintel/io/class_map.hpp"
#include "lintel/io/frame_source.hpp"
#include "lintel/io/frame_stream.hpp"
#include "lintel/io/png_check.hpp"
#include "lintel/io/scene_graph_json.hpp"
#include "lintel/io/trajectory.hpp"
#include "lintel/pipeline/config.hpp"
#include "tiny_sequences.hpp"

namespace lintel::io {
namespace {
using test::expectErrorMentions;
using test::TempDir;
using test::writeText;

auto opener(const std::filesystem::path& dir) {
  return [dir] { openDataset(dir, DatasetOptions{}); };
}

TEST(BadInput, MissingDatasetFolder) {
  TempDir dir;
  expectErrorMentions<IoError>(opener(dir / "nope"), {(dir / "nope").string(), "not found"});
}

TEST(BadInput, FolderWithNoDataset) {
  TempDir dir;
  writeText(dir / "readme.txt", "nothing here\n");
  expectErrorMentions<DataError>(opener(dir.path()), {dir.path().string(), "no dataset found"});
}

TEST(BadInput, MissingDepthList) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  std::filesystem::remove(dir / "depth.txt");
  expectErrorMentions<IoError>(opener(dir.path()), {(dir / "depth.txt").string(), "not found"});
}

TEST(BadInput, ListedImageMissing) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  std::filesystem::remove(dir / "rgb" / "1.100000.png");
  // Line 3 of rgb.txt (after the comment) lists the missing file.
  expectErrorMentions<IoError>(opener(dir.path()),
                               {(dir / "rgb.txt").string() + ":3", "1.100000.png", "not found"});
}

TEST(BadInput, CorruptPng) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  writeText(dir / "depth" / "1.105000.png", "\x89PNG\r\n\x1a\n this is not really a png");
  const auto seq = openDataset(dir.path(), DatasetOptions{});
  expectErrorMentions<ParseError>([&] { seq->read(1); }, {"1.105000.png", "not a readable image"});
}

// The bytes of a file, and a file of bytes.
std::vector<unsigned char> readBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void writeBytes(const std::filesystem::path& file, const std::vector<unsigned char>& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

TEST(PngCheck, Crc32OfTheCheckString) {
  const std::string text = "123456789";  // the standard check value of CRC-32
  EXPECT_EQ(crc32(reinterpret_cast<const unsigned char*>(text.data()), text.size()), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

// A truncated or bit-flipped PNG is refused before libpng sees it (libpng printed its own line
// beside Lintel's), naming the chunk.
TEST(BadInput, TruncatedAndBitFlippedPngNameTheChunk) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  const auto png = dir / "depth" / "1.105000.png";
  const std::vector<unsigned char> good = readBytes(png);
  ASSERT_NO_THROW(checkPngStructure(good, png));
  const auto seq = openDataset(dir.path(), DatasetOptions{});

  std::vector<unsigned char> truncated(good.begin(), good.end() - 20);  // IEND and IDAT's end lost
  writeBytes(png, truncated);
  expectErrorMentions<ParseError>(
      [&] { seq->read(1); },
      {png.string() + ": not a readable image: truncated PNG: chunk 'IDAT' at byte 33 "
                      "runs past the end of the file"});
  std::vector<unsigned char> flipped = good;
  flipped[good.size() - 20] ^= 0x10;  // a bit of the image data
  writeBytes(png, flipped);
  expectErrorMentions<ParseError>(
      [&] { seq->read(1); },
      {png.string() +
       ": not a readable image: corrupt PNG: chunk 'IDAT' at byte 33: CRC mismatch"});
  std::vector<unsigned char> header = good;
  header[16] ^= 0x01;  // the width, in IHDR
  expectErrorMentions<ParseError>([&] { checkPngStructure(header, png); },
                                  {"corrupt PNG: chunk 'IHDR' at byte 8: CRC mismatch"});
  std::vector<unsigned char> no_end(good.begin(), good.end() - 12);  // IEND alone lost
  expectErrorMentions<ParseError>([&] { checkPngStructure(no_end, png); },
                                  {"truncated PNG", "before IEND"});
}

// A PNG of the given chunks, with their lengths and CRCs right.
std::vector<unsigned char> pngOf(
    const std::vector<std::pair<std::string, std::vector<unsigned char>>>& chunks) {
  std::vector<unsigned char> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  auto put32 = [&](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
      out.push_back(static_cast<unsigned char>(v >> shift));
  };
  for (const auto& [type, data] : chunks) {
    put32(static_cast<std::uint32_t>(data.size()));
    std::vector<unsigned char> body(type.begin(), type.end());
    body.insert(body.end(), data.begin(), data.end());
    out.insert(out.end(), body.begin(), body.end());
    put32(crc32(body.data(), body.size()));
  }
  return out;
}

// Chunks whose CRCs are right but whose image data is not: libpng printed its own line before
// Lintel's (found by the mutation check). Its words now join Lintel's one message.
TEST(BadInput, PngWithCorruptImageDataUnderValidCrcs) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  const auto png = dir / "depth" / "1.105000.png";
  const std::vector<unsigned char> good = readBytes(png);
  // The tiny PNG is IHDR (13 bytes at 8), one IDAT (at 33), IEND.
  const std::vector<unsigned char> ihdr(good.begin() + 16, good.begin() + 29);
  const std::uint32_t idat_length =
      (good[33] << 24) | (good[34] << 16) | (good[35] << 8) | good[36];
  const std::vector<unsigned char> idat(good.begin() + 41, good.begin() + 41 + idat_length);
  ASSERT_EQ(pngOf({{"IHDR", ihdr}, {"IDAT", idat}, {"IEND", {}}}), good);
  const auto seq = openDataset(dir.path(), DatasetOptions{});

  const std::vector<unsigned char> half(idat.begin(), idat.begin() + idat.size() / 2);
  writeBytes(png, pngOf({{"IHDR", ihdr}, {"IDAT", half}, {"IEND", {}}}));
  expectErrorMentions<ParseError>(
      [&] { seq->read(1); },
      {png.string() +
       ": not a readable image: corrupt PNG data (libpng error: Not enough image data)"});
  const std::vector<unsigned char> tail(idat.begin() + 2, idat.end());  // the zlib header lost
  writeBytes(png, pngOf({{"IHDR", ihdr}, {"IDAT", tail}, {"IEND", {}}}));
  expectErrorMentions<ParseError>(
      [&] { seq->read(1); },
      {png.string() +
       ": not a readable image: corrupt PNG: chunk 'IDAT' at byte 33: the image data "
       "does not start a zlib stream"});
  // Data after the end of the zlib stream: libpng warns (a warning line) and decodes.
  std::vector<unsigned char> extra = idat;
  extra.insert(extra.end(), {'x', 'y', 'z'});
  writeBytes(png, pngOf({{"IHDR", ihdr}, {"IDAT", extra}, {"IEND", {}}}));
  EXPECT_NEAR(seq->read(1).depth.at<float>(5, 7), test::tinyDepth(1, 7, 5), 1e-3);
}

TEST(BadInput, ColourAndDepthOfDifferentSizes) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  writePng(dir / "rgb" / "1.100000.png", cv::Mat(12, 16, CV_8UC3, cv::Scalar(1, 2, 3)));
  const auto seq = openDataset(dir.path(), DatasetOptions{});
  expectErrorMentions<DataError>([&] { seq->read(1); }, {"rgb/1.100000.png", "16x12", "8x6"});
}

TEST(BadInput, DepthThatIsNotSixteenBit) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 1);
  writePng(dir / "depth" / "1.005000.png", cv::Mat(6, 8, CV_8UC1, cv::Scalar(9)));
  expectErrorMentions<ParseError>(opener(dir.path()), {"1.005000.png", "16-bit"});
}

TEST(BadInput, MalformedLineInRgbList) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  writeText(dir / "rgb.txt", "# rgb\n1.000000 rgb/1.000000.png\n1.100000\n");
  expectErrorMentions<ParseError>(opener(dir.path()),
                                  {(dir / "rgb.txt").string() + ":3", "timestamp filename"});
}

TEST(BadInput, MalformedTimestampInDepthList) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  writeText(dir / "depth.txt", "1.005000 depth/1.005000.png\n1.1o5 depth/1.105000.png\n");
  expectErrorMentions<ParseError>(opener(dir.path()),
                                  {(dir / "depth.txt").string() + ":2", "'1.1o5'"});
}

TEST(BadInput, MalformedGroundTruthLine) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  writeText(dir / "groundtruth.txt", "# gt\n1.0 0 0 0 0 0 0 1\n1.1 0 0 0 0 0 1\n");
  expectErrorMentions<ParseError>(opener(dir.path()),
                                  {(dir / "groundtruth.txt").string() + ":3", "8 fields"});
}

TEST(BadInput, NonFiniteNumberInGroundTruth) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  writeText(dir / "groundtruth.txt", "1.0 0 0 0 0 0 0 1\n1.1 nan 0 0 0 0 0 1\n");
  expectErrorMentions<ParseError>(opener(dir.path()),
                                  {(dir / "groundtruth.txt").string() + ":2", "finite"});
}

TEST(BadInput, NonUnitQuaternion) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  writeText(dir / "groundtruth.txt", "1.0 0 0 0 0 0 0 1\n1.1 0 0 0 0.5 0 0 0.5\n");
  expectErrorMentions<ParseError>(
      opener(dir.path()), {(dir / "groundtruth.txt").string() + ":2", "quaternion is not unit"});
}

TEST(BadInput, TwoDifferentPosesAtOneTimestampNameBothLines) {
  TempDir dir;
  writeText(dir / "t.txt",
            "# t tx ty tz qx qy qz qw\n1.0 0 0 0 0 0 0 1\n1.1 0 0 0 0 0 0 1\n1.0 2 0 0 0 0 0 1\n");
  expectErrorMentions<ParseError>(
      [&] { readTumTrajectory(dir / "t.txt"); },
      {(dir / "t.txt").string() + ":4",
       "a second, different pose at timestamp 1.000000 (first on line 2)"});
  // A line repeated exactly is read once.
  writeText(dir / "same.txt", "1.0 2 0 0 0 0 0 1\n1.1 0 0 0 0 0 0 1\n1.0 2 0 0 0 0 0 1\n");
  const auto poses = readTumTrajectory(dir / "same.txt");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].timestamp, 1.0);
  EXPECT_EQ(poses[0].T_world_cam.translation().x(), 2.0);
}

TEST(BadInput, PosesForFramesNamesAnEmptyTrajectoryAndTheRangeItCovers) {
  TempDir dir;
  std::vector<FrameFiles> frames(2);
  frames[0].name = "a", frames[0].timestamp = 1.0;
  frames[1].name = "b", frames[1].timestamp = 1.5;
  writeText(dir / "empty.txt", "# timestamp tx ty tz qx qy qz qw\n");
  expectErrorMentions<DataError>([&] { posesForFrames(dir / "empty.txt", frames, 0.02); },
                                 {(dir / "empty.txt").string() + ": empty trajectory"});
  writeText(dir / "t.txt", "0.99 0 0 0 0 0 0 1\n1.2 1 0 0 0 0 0 1\n");
  expectErrorMentions<DataError>(
      [&] { posesForFrames(dir / "t.txt", frames, 0.02); },
      {(dir / "t.txt").string() + ": no pose within 0.020000 s of frame b (timestamp 1.500000)",
       "its 2 poses span 0.990000 to 1.200000 s"});
  frames.pop_back();
  const auto poses = posesForFrames(dir / "t.txt", frames, 0.02);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].translation().x(), 0.0);
}

TEST(BadInput, MalformedPoseMatrix) {
  TempDir dir;
  test::writeTinyFrameFolder(dir.path(), 2);
  writeText(dir / "frame-000101.pose.txt", "1 0 0 0\n0 1 0 0\n0 0 1\n0 0 0 1\n");
  expectErrorMentions<ParseError>(opener(dir.path()), {"frame-000101.pose.txt:3", "4 fields"});
}

TEST(BadInput, NonFinitePoseMatrix) {
  TempDir dir;
  test::writeTinyFrameFolder(dir.path(), 2);
  writeText(dir / "frame-000100.pose.txt", "1 0 0 -inf\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  expectErrorMentions<ParseError>(opener(dir.path()), {"frame-000100.pose.txt:1", "finite"});
}

TEST(BadInput, NonRigidPoseMatrix) {
  TempDir dir;
  test::writeTinyFrameFolder(dir.path(), 1);
  writeText(dir / "frame-000100.pose.txt", "2 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  expectErrorMentions<ParseError>(opener(dir.path()),
                                  {"frame-000100.pose.txt", "not a rigid transform"});
}

TEST(BadInput, EmptySequence) {
  TempDir dir;
  writeText(dir / "rgb.txt", "# nothing\n");
  writeText(dir / "depth.txt", "# nothing\n");
  expectErrorMentions<DataError>(opener(dir.path()), {dir.path().string(), "no frames"});
}

TEST(BadInput, UnknownConfigKeyIsNamed) {
  TempDir dir;
  writeText(dir / "c.yaml", "dataset:\n  max_time_difference: 0.03\n  tum_depht_scale: 5000\n");
  expectErrorMentions<ConfigError>([&] { pipeline::loadConfig(dir / "c.yaml"); },
                                   {(dir / "c.yaml").string() + ":3", "dataset.tum_depht_scale"});
}

TEST(BadInput, UnknownConfigSectionIsNamed) {
  TempDir dir;
  writeText(dir / "c.yaml", "mapping_typo:\n  x: 1\n");
  expectErrorMentions<ConfigError>([&] { pipeline::loadConfig(dir / "c.yaml"); },
                                   {"c.yaml:1", "mapping_typo"});
}

TEST(BadInput, WrongConfigTypeIsNamed) {
  TempDir dir;
  writeText(dir / "c.yaml", "dataset:\n  info_sample_frames: many\n");
  expectErrorMentions<ConfigError>(
      [&] { pipeline::loadConfig(dir / "c.yaml"); },
      {"c.yaml:2", "dataset.info_sample_frames", "an integer", "many"});
}

TEST(BadInput, OutOfRangeConfigValueIsNamed) {
  TempDir dir;
  writeText(dir / "c.yaml", "dataset:\n  tum_depth_scale: -1\n");
  expectErrorMentions<ConfigError>([&] { pipeline::loadConfig(dir / "c.yaml"); },
                                   {"c.yaml", "dataset.tum_depth_scale", "positive"});
}

// nlohmann throws out_of_range, not parse_error, for a number beyond a double: it was an
// internal error (exit 2). An integer beyond int wrapped around (4294967297 read as 1).
TEST(BadInput, JsonNumbersTooLargeAreNamed) {
  TempDir dir;
  const std::string graph = R"({"format": "lintel-scene-graph", "version": 1, "keyframes": [],
    "walls": [], "grounds": [], "doors": [], "passages": [], "windows": [], "rooms": [],
    "floors": [], "edges": []})";
  writeText(dir / "sg.json", graph);
  EXPECT_TRUE(readSceneGraph(dir / "sg.json").walls.empty());
  std::string huge = graph;
  huge.replace(huge.find("\"version\": 1"), 12, "\"version\": 1e999");
  writeText(dir / "huge.json", huge);
  expectErrorMentions<ParseError>(
      [&] { readSceneGraph(dir / "huge.json"); },
      {(dir / "huge.json").string() + ": malformed JSON: number overflow parsing '1e999'"});
  std::string wrapped = graph;
  wrapped.replace(wrapped.find("\"version\": 1"), 12, "\"version\": 4294967297");
  writeText(dir / "wrapped.json", wrapped);
  expectErrorMentions<ConfigError>(
      [&] { readSceneGraph(dir / "wrapped.json"); },
      {"wrapped.json: version: must be an integer from -2147483648 to 2147483647"});
}

TEST(BadInput, MalformedYaml) {
  TempDir dir;
  writeText(dir / "c.yaml", "dataset:\n  a: [1, 2\n");
  expectErrorMentions<ParseError>([&] { pipeline::loadConfig(dir / "c.yaml"); },
                                  {"c.yaml:", "malformed YAML"});
}

TEST(BadInput, ClassMapWithUnknownClass) {
  TempDir dir;
  writeText(dir / "map.yaml", "0: other\n1: wal\n");
  expectErrorMentions<ConfigError>([&] { readClassMap(dir / "map.yaml"); },
                                   {"map.yaml:2", "unknown class 'wal'"});
  writeText(dir / "map2.yaml", "x: wall\n");
  expectErrorMentions<ConfigError>([&] { readClassMap(dir / "map2.yaml"); },
                                   {"map2.yaml:1", "'x'"});
}

// yaml-cpp keeps both entries of a duplicated key; the config read the first, the class map the
// last (one duplicate turned every wall into floor). Each is an error naming both lines.
TEST(BadInput, DuplicateYamlKeysNameBothLines) {
  TempDir dir;
  writeText(dir / "map.yaml", "0: other\n1: wall\n2: door\n1: floor\n");
  expectErrorMentions<ConfigError>(
      [&] { readClassMap(dir / "map.yaml"); },
      {(dir / "map.yaml").string() + ":4", "duplicate key '1'", "first on line 2"});
  writeText(dir / "map2.yaml", "1: wall\n01: floor\n");
  expectErrorMentions<ConfigError>([&] { readClassMap(dir / "map2.yaml"); },
                                   {"map2.yaml:2", "label value 1 given twice", "first on line 1"});
  writeText(dir / "c.yaml",
            "dataset:\n  tum_depth_scale: 5000\n  frame_folder_fps: 15\n  tum_depth_scale: 1000\n");
  expectErrorMentions<ConfigError>(
      [&] { pipeline::loadConfig(dir / "c.yaml"); },
      {(dir / "c.yaml").string() + ":4", "duplicate key 'tum_depth_scale'", "first on line 2"});
  writeText(dir / "c2.yaml",
            "dataset:\n  frame_folder_fps: 15\nmapping: {}\ndataset:\n  tum_depth_scale: 1000\n");
  expectErrorMentions<ConfigError>([&] { pipeline::loadConfig(dir / "c2.yaml"); },
                                   {"c2.yaml:4", "duplicate key 'dataset'", "first on line 1"});
  // Aliases of aliases name 2^25 nodes: each is checked once, at its place in the text (the
  // check took minutes), and the config reader names the first unknown section.
  std::string bomb = "a0: &a0 [1, 2]\n";
  for (int i = 1; i <= 25; ++i) {
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) +
            ", *a" + std::to_string(i - 1) + "]\n";
  }
  writeText(dir / "bomb.yaml", bomb);
  expectErrorMentions<ConfigError>([&] { pipeline::loadConfig(dir / "bomb.yaml"); },
                                   {"bomb.yaml:1: unknown section 'a0'"});
  writeText(dir / "camera.yaml", "fx: 500\nfy: 500\ncx: 320\ncy: 240\nfx: 525\n");
  expectErrorMentions<ConfigError>([&] { readCameraYaml(dir / "camera.yaml"); },
                                   {"camera.yaml:5", "duplicate key 'fx'", "first on line 1"});
}

TEST(BadInput, LabelImagesMissing) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 2);
  writeText(dir / "labels" / "class_map.yaml", "1: wall\n");
  writePng(dir / "labels" / "1.000000.png", cv::Mat(6, 8, CV_8UC1, cv::Scalar(1)));
  DatasetOverrides overrides;
  overrides.labels_dir = dir / "labels";
  expectErrorMentions<IoError>([&] { openDataset(dir.path(), DatasetOptions{}, overrides); },
                               {"labels", "no label image for frame 1.100000"});
  overrides.labels_dir = dir / "no-such-labels";
  expectErrorMentions<IoError>([&] { openDataset(dir.path(), DatasetOptions{}, overrides); },
                               {"no-such-labels", "not found"});
}

TEST(BadInput, LabelsWithoutClassMap) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 1);
  writePng(dir / "labels" / "1.000000.png", cv::Mat(6, 8, CV_8UC1, cv::Scalar(1)));
  DatasetOverrides overrides;
  overrides.labels_dir = dir / "labels";
  expectErrorMentions<IoError>([&] { openDataset(dir.path(), DatasetOptions{}, overrides); },
                               {"labels", "class map"});
}

// Found by fuzz_camera_yaml (issue 17): "!{}: 519.0", a map as a key, threw yaml-cpp's
// BadConversion ("internal error" for the user).
TEST(BadInput, CameraYamlKeyThatIsNotANameIsAConfigError) {
  const auto file = lintel::test::fixtureDir() / "fuzz" / "camera_yaml_map_as_key.yaml";
  expectErrorMentions<ConfigError>([&] { readCameraYaml(file); }, {"camera_yaml_map_as_key.yaml:1", "a key must be a name"});
}

TEST(BadInput, CameraYamlUnknownKeyAndBadOption) {
  TempDir dir;
  writeText(dir / "camera.yaml", "fx: 500\nfy: 500\ncx: 320\ncy: 240\nfocal: 3\n");
  expectErrorMentions<ConfigError>([&] { readCameraYaml(dir / "camera.yaml"); },
                                   {"camera.yaml:5", "'focal'"});
  expectErrorMentions<ConfigError>([] { parseIntrinsicsOption("500,500,320"); },
                                   {"--intrinsics", "3 values"});
  expectErrorMentions<ConfigError>([] { parseIntrinsicsOption("500,x,320,240"); },
                                   {"--intrinsics", "'x'"});
}

// Intrinsics that cannot belong to the 8 x 6 tiny images, from each place intrinsics enter.
// They used to give an empty or fan-shaped map without a word.
TEST(BadInput, IntrinsicsThatCannotBelongToTheImagesNameTheirSource) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 1);
  const std::string yaml = (dir / "camera.yaml").string();
  writeText(dir / "camera.yaml", "fx: 7\nfy: 7\ncx: 3.5\ncy: 2.5\n");
  EXPECT_EQ(openDataset(dir.path(), DatasetOptions{})->intrinsics().fx, 7.0);  // a 59 degree view
  writeText(dir / "camera.yaml", "fx: 7\nfy: 7\ncx: 900\ncy: 2.5\n");
  expectErrorMentions<ConfigError>(
      opener(dir.path()),
      {yaml + ": intrinsics that cannot belong to the images: cx 900 is off the 8 x 6 image"});
  writeText(dir / "camera.yaml", "fx: 7\nfy: 7\ncx: 3.5\ncy: -1\n");
  expectErrorMentions<ConfigError>(opener(dir.path()), {yaml, "cy -1 is off the 8 x 6 image"});
  writeText(dir / "camera.yaml", "fx: 1e-9\nfy: 7\ncx: 3.5\ncy: 2.5\n");
  expectErrorMentions<ConfigError>(
      opener(dir.path()),
      {yaml, "fx 1e-09 gives a field of view of 180 degrees across 8 pixels (10 to 170 expected)"});
  writeText(dir / "camera.yaml", "fx: 7\nfy: 1e9\ncx: 3.5\ncy: 2.5\n");
  expectErrorMentions<ConfigError>(opener(dir.path()), {yaml, "fy 1e+09 gives a field of view of"});

  DatasetOverrides overrides;
  overrides.intrinsics = "1e9,7,3.5,2.5";
  expectErrorMentions<ConfigError>(
      [&] { openDataset(dir.path(), DatasetOptions{}, overrides); },
      {"--intrinsics: intrinsics that cannot belong to the images: fx 1e+09"});

  TempDir frames;
  test::writeTinyFrameFolder(frames.path(), 1);
  writeText(frames / "camera-intrinsics.txt", "585 0 320\n0 585 240\n0 0 1\n");  // for 640 x 480
  expectErrorMentions<ConfigError>(
      opener(frames.path()),
      {(frames / "camera-intrinsics.txt").string(), "cx 320 is off the 8 x 6 image"});
}

// --intrinsics takes precedence over the files beside the data: they are not read (camera.yaml
// only for a depth scale the option leaves out).
TEST(BadInput, GivenIntrinsicsSkipTheFilesBesideTheData) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 1);
  writeText(dir / "camera.yaml",
            "fx: 500\nfy: 500\ncx: 320\ncy: 240\nfocal: 3\ndepth_scale: 1000\n");
  DatasetOverrides overrides;
  overrides.intrinsics = "7,7,3.5,2.5";
  const auto seq = openDataset(dir.path(), DatasetOptions{}, overrides);
  EXPECT_EQ(seq->intrinsics().fx, 7.0);
  EXPECT_EQ(seq->intrinsics().depth_scale, 1000.0);
  overrides.intrinsics = "7,7,3.5,2.5,5000";
  EXPECT_EQ(openDataset(dir.path(), DatasetOptions{}, overrides)->intrinsics().depth_scale, 5000.0);

  TempDir frames;
  test::writeTinyFrameFolder(frames.path(), 1);
  writeText(frames / "camera-intrinsics.txt", "not a matrix\n");
  EXPECT_EQ(openDataset(frames.path(), DatasetOptions{}, overrides)->intrinsics().cx, 3.5);
  expectErrorMentions<ParseError>(opener(frames.path()), {"camera-intrinsics.txt"});
}

// Calibration tools write distortion coefficients (and a model): accepted, and taken as ignored
// (the warning is the CLI test's).
TEST(BadInput, CameraYamlWithDistortionReads) {
  TempDir dir;
  const std::string k = "fx: 500\nfy: 500\ncx: 320\ncy: 240\n";
  writeText(dir / "zero.yaml", k + "distortion_model: plumb_bob\ndistortion: [0, 0, 0, 0, 0]\n");
  const IntrinsicsSpec zero = readCameraYaml(dir / "zero.yaml");
  EXPECT_EQ(zero.distortion, std::vector<double>(5, 0.0));
  EXPECT_FALSE(zero.hasDistortion());
  EXPECT_EQ(zero.camera.fx, 500.0);
  writeText(dir / "some.yaml", k + "distortion: [0.1, -0.2, 0, 0, 0.01]\n");
  const IntrinsicsSpec some = readCameraYaml(dir / "some.yaml");
  EXPECT_EQ(some.distortion, (std::vector<double>{0.1, -0.2, 0, 0, 0.01}));
  EXPECT_TRUE(some.hasDistortion());
  writeText(dir / "bad.yaml", k + "distortion: 0.1\n");
  expectErrorMentions<ConfigError>([&] { readCameraYaml(dir / "bad.yaml"); },
                                   {"bad.yaml:5", "'distortion' must be a list of coefficients"});
  writeText(dir / "bad2.yaml", k + "distortion: [0.1, x]\n");
  expectErrorMentions<ConfigError>([&] { readCameraYaml(dir / "bad2.yaml"); },
                                   {"bad2.yaml:5", "distortion", "'x'"});
}

TEST(BadInput, FrameWithNoValidDepthIsSkippedAndCounted) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 3);
  writePng(dir / "depth" / "1.105000.png", cv::Mat(6, 8, CV_16UC1, cv::Scalar(0)));
  const auto seq = openDataset(dir.path(), DatasetOptions{});
  std::vector<std::size_t> used;
  const SkippedFrames skipped =
      forEachFrame(*seq, {0, 1, 2}, [&](const Frame& f) { used.push_back(f.index); });
  EXPECT_EQ(used, (std::vector<std::size_t>{0, 2}));
  ASSERT_EQ(skipped.count(), 1u);
  EXPECT_EQ(skipped.no_valid_depth[0], "1.100000");
}

TEST(BadInput, UnreadableFrameIsSkippedAndNamedUnlessStrict) {
  TempDir dir;
  test::writeTinyTum(dir.path(), 3);
  writeText(dir / "rgb" / "1.100000.png", "not a png at all");  // frame 1's colour image
  const auto seq = openDataset(dir.path(), DatasetOptions{});
  std::vector<std::size_t> used;
  const SkippedFrames skipped =
      forEachFrame(*seq, {0, 1, 2}, [&](const Frame& f) { used.push_back(f.index); });
  EXPECT_EQ(used, (std::vector<std::size_t>{0, 2}));
  ASSERT_EQ(skipped.unreadable.size(), 1u);
  EXPECT_NE(skipped.unreadable[0].find("1.100000.png"), std::string::npos) << skipped.unreadable[0];
  EXPECT_EQ(skipped.count(), 1u);
  expectErrorMentions<ParseError>(
      [&] {
        forEachFrame(
            *seq, {0, 1, 2}, [](const Frame&) {}, {}, /*strict=*/true);
      },
      {"1.100000.png"});
}

}  // namespace
}  // namespace lintel::io
