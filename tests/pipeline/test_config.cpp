#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "lintel/pipeline/config.hpp"
#include "../test_util.hpp"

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
  test::expectErrorMentions<ConfigError>([&] { loadConfig(dir / "rooms.yaml"); }, {"rooms.yaml", "storey_min_height"});
  test::writeText(dir / "passages.yaml", "passages:\n  dark_max_incidence_deg: 120\n");
  test::expectErrorMentions<ConfigError>([&] { loadConfig(dir / "passages.yaml"); },
                                         {"passages.yaml", "dark_max_incidence_deg"});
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
