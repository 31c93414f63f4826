#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "lintel/pipeline/config.hpp"

namespace lintel::pipeline {
namespace {

TEST(Config, DumpReadsBackAsTheSameValues) {
  Config changed;
  changed.dataset.max_time_difference = 0.031;
  changed.dataset.info_sample_frames = 7;
  test::TempDir dir;
  test::writeText(dir / "c.yaml", dumpConfigYaml(changed));
  const Config back = loadConfig(dir / "c.yaml");
  EXPECT_DOUBLE_EQ(back.dataset.max_time_difference, 0.031);
  EXPECT_EQ(back.dataset.info_sample_frames, 7);
  EXPECT_EQ(dumpConfigYaml(back), dumpConfigYaml(changed));
}

TEST(Config, PartialFileKeepsOtherDefaults) {
  test::TempDir dir;
  test::writeText(dir / "c.yaml", "dataset:\n  frame_folder_fps: 15\n");
  const Config c = loadConfig(dir / "c.yaml");
  EXPECT_DOUBLE_EQ(c.dataset.frame_folder_fps, 15.0);
  EXPECT_DOUBLE_EQ(c.dataset.tum_depth_scale, io::DatasetOptions{}.tum_depth_scale);
  test::writeText(dir / "empty.yaml", "");
  EXPECT_DOUBLE_EQ(loadConfig(dir / "empty.yaml").dataset.max_time_difference, 0.02);
}

TEST(Config, OutOfRangeRoomAndPassageKeysAreNamed) {
  test::TempDir dir;
  test::writeText(dir / "rooms.yaml", "rooms:\n  storey_min_height: 0\n");
  test::expectErrorMentions<ConfigError>([&] { loadConfig(dir / "rooms.yaml"); },
                                         {"rooms.yaml", "storey_min_height"});
  test::writeText(dir / "passages.yaml", "passages:\n  dark_max_incidence_deg: 120\n");
  test::expectErrorMentions<ConfigError>([&] { loadConfig(dir / "passages.yaml"); },
                                         {"passages.yaml", "dark_max_incidence_deg"});
}

// A simulated camera whose principal point was 1e308 aborted inside Embree (found by the
// mutation check): the camera section must describe a camera that could exist.
TEST(Config, ImpossibleSimulatedCameraIsRefused) {
  test::TempDir dir;
  test::writeText(
      dir / "ok.yaml",
      "camera:\n  width: 80\n  height: 60\n  fx: 65.6\n  fy: 65.6\n  cx: 39.5\n  cy: 29.5\n");
  EXPECT_EQ(loadConfig(dir / "ok.yaml").camera.width, 80);
  test::writeText(dir / "cx.yaml", "camera:\n  cx: 1e308\n");
  test::expectErrorMentions<ConfigError>(
      [&] { loadConfig(dir / "cx.yaml"); },
      {(dir / "cx.yaml").string() +
       ":2: camera: not a camera that could exist: cx 1e+308 is off the "
       "640 x 480 image"});
  test::writeText(dir / "fx.yaml", "sensor:\n  rgb_sigma: 2\ncamera:\n  fx: 1e-9\n");
  test::expectErrorMentions<ConfigError>(
      [&] { loadConfig(dir / "fx.yaml"); },
      {"fx.yaml:4: camera: not a camera that could exist: fx 1e-09"});
  test::writeText(dir / "fps.yaml", "camera:\n  fps: 1e9\n");
  test::expectErrorMentions<ConfigError>([&] { loadConfig(dir / "fps.yaml"); },
                                         {"fps.yaml:2: camera.fps must be at most 1000"});
}

TEST(Config, DocsAreInSyncWithTheCode) {
  std::ifstream in(test::sourceDir() / "docs" / "config.md");
  ASSERT_TRUE(in) << "docs/config.md missing";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), configMarkdown())
      << "docs/config.md is stale: regenerate it with `lintel config --markdown > docs/config.md`";
}

}  // namespace
}  // namespace lintel::pipeline
