// Segmenter files (docs/segmentation.md): what they say, and one clear error naming the file,
// line and key for each thing that can be wrong with them.
#include <string>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/segmenter_yaml.hpp"

namespace lintel::io {
namespace {

namespace fs = std::filesystem;

// A valid file, key by key; a test drops or replaces one line.
const std::vector<std::string> kLines = {"model: model.onnx",
                                         "input_width: 32",
                                         "input_height: 24",
                                         "channel_order: BGR",
                                         "mean: [1, 2, 3]",
                                         "scale: [0.5, 0.25, 0.125]",
                                         "output_layout: nhwc",
                                         "num_classes: 4",
                                         "class_names: [red, green, blue, dark]",
                                         "classes: {red: wall, 1: floor, blue: door, 3: window}"};

struct SegmenterFile {
  test::TempDir dir;
  fs::path yaml = dir / "seg.yaml";
  // Writes kLines with line `index` replaced by `line` (dropped when empty); index -1 keeps all.
  explicit SegmenterFile(int index = -1, const std::string& line = "") {
    test::writeText(dir / "model.onnx", "a model");
    std::string text;
    for (int i = 0; i < static_cast<int>(kLines.size()); ++i) {
      const std::string& l = i == index ? line : kLines[static_cast<std::size_t>(i)];
      if (!l.empty()) text += l + "\n";
    }
    test::writeText(yaml, text);
  }
};

TEST(SegmenterYaml, ReadsEveryKey) {
  SegmenterFile f;
  const SegmenterSpec spec = readSegmenterYaml(f.yaml);
  EXPECT_EQ(spec.model, f.dir / "model.onnx");  // relative to the YAML's folder
  EXPECT_EQ(spec.input_width, 32);
  EXPECT_EQ(spec.input_height, 24);
  EXPECT_FALSE(spec.rgb);
  EXPECT_EQ(spec.mean, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(spec.scale, (std::array<double, 3>{0.5, 0.25, 0.125}));
  EXPECT_EQ(spec.layout, ScoreLayout::kNhwc);
  using enum SemanticClass;
  EXPECT_EQ(spec.classes, (std::vector<SemanticClass>{kWall, kFloor, kDoor, kWindow}));
}

TEST(SegmenterYaml, OneScaleStandsForEveryChannelAndUnnamedClassesAreOther) {
  SegmenterFile f(5, "scale: 0.5");
  EXPECT_EQ(readSegmenterYaml(f.yaml).scale, (std::array<double, 3>{0.5, 0.5, 0.5}));
  SegmenterFile g(9, "classes: {green: floor}");
  using enum SemanticClass;
  EXPECT_EQ(readSegmenterYaml(g.yaml).classes,
            (std::vector<SemanticClass>{kOther, kFloor, kOther, kOther}));
}

TEST(SegmenterYaml, EveryKeyButClassNamesIsRequired) {
  const std::vector<std::string> keys = {"model", "input_width", "input_height",  "channel_order",
                                         "mean",  "scale",       "output_layout", "num_classes"};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    SegmenterFile f(static_cast<int>(i), "");
    test::expectErrorMentions<ConfigError>(
        [&] { readSegmenterYaml(f.yaml); },
        {f.yaml.string(), "missing required key '" + keys[i] + "'"});
  }
  SegmenterFile f(9, "");
  test::expectErrorMentions<ConfigError>([&] { readSegmenterYaml(f.yaml); },
                                         {"missing required key 'classes'"});
}

TEST(SegmenterYaml, BadValuesNameTheirLineAndKey) {
  struct Case {
    int line;
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {0, "model_file: x.onnx", ":1: unknown key 'model_file'"},
      {1, "input_width: wide", ":2: key 'input_width' must be an integer, got 'wide'"},
      {2, "input_height: 0", ":3: key 'input_height' must be within 1..8192, got 0"},
      {3, "channel_order: rgb", ":4: key 'channel_order' must be RGB or BGR, got 'rgb'"},
      {4, "mean: [1, 2]", ":5: key 'mean' must be a list of 3 numbers"},
      {5, "scale: 0", ":6: key 'scale' must not be 0"},
      {6, "output_layout: chw", ":7: key 'output_layout' must be nchw or nhwc, got 'chw'"},
      {7, "num_classes: -2", ":8: key 'num_classes' must be within 1..65536, got -2"},
      {8, "class_names: [red, green]",
       ":9: key 'class_names' must be a list of num_classes (4) names"},
      {8, "class_names: [red, red, blue, dark]", ":9: key 'class_names': 'red' named twice"},
      {9, "classes: {4: wall}",
       ":10: key 'classes': '4' is neither a class index 0..3 nor a name in class_names"},
      {9, "classes: {purple: wall}", ":10: key 'classes': 'purple' is neither a class index 0..3"},
      {9, "classes: {red: wall, 0: floor}",
       ":10: key 'classes': model class 0 given twice (as 'red' and '0')"},
      {9, "classes: {red: sofa}", ":10: key 'classes': unknown Lintel class 'sofa' (known: wall"},
      {9, "classes: [wall, floor]", ":10: key 'classes' must be a map 'model class: Lintel class'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    SegmenterFile f(c.line, c.text);
    test::expectErrorMentions<ConfigError>([&] { readSegmenterYaml(f.yaml); },
                                           {f.yaml.string() + c.message});
  }
}

TEST(SegmenterYaml, AMissingModelOrFileIsAnIoErrorNamingIt) {
  SegmenterFile f(0, "model: nowhere.onnx");
  test::expectErrorMentions<IoError>([&] { readSegmenterYaml(f.yaml); },
                                     {f.yaml.string() + ":1: key 'model': model file " +
                                      (f.dir / "nowhere.onnx").string() + " not found"});
  fs::create_directories(f.dir / "folder.onnx");
  SegmenterFile g(0, "model: " + (f.dir / "folder.onnx").string());
  test::expectErrorMentions<IoError>([&] { readSegmenterYaml(g.yaml); },
                                     {"folder.onnx is not a file"});
  test::expectErrorMentions<IoError>([&] { readSegmenterYaml(f.dir / "none.yaml"); },
                                     {(f.dir / "none.yaml").string(), "file not found"});
}

}  // namespace
}  // namespace lintel::io
