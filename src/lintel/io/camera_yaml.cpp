#include "lintel/io/camera_yaml.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"
#include "lintel/io/text_file.hpp"
#include "lintel/io/yaml_util.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {

YAML::Node loadCameraYaml(const fs::path& file) {
  const YAML::Node root = loadYamlFile(file);
  if (!root.IsMap()) throw ConfigError(where(file) + ": expected a map of intrinsics keys");
  return root;
}

double readDepthScale(const fs::path& file, const YAML::Node& root) {
  const double scale = yamlScalar<double>(file, root["depth_scale"], "depth_scale", "a number");
  if (!(scale > 0))
    throw ConfigError(yamlWhere(file, root["depth_scale"]) + ": depth_scale must be positive");
  return scale;
}

// Calibration tools write distortion coefficients (and a model name): read and checked, to be
// ignored (Lintel assumes rectified images).
std::vector<double> readDistortion(const fs::path& file, const YAML::Node& root) {
  if (root["distortion_model"]) {
    yamlScalar<std::string>(file, root["distortion_model"], "distortion_model", "a model name");
  }
  const YAML::Node d = root["distortion"];
  if (!d) return {};
  if (!d.IsSequence()) {
    throw ConfigError(yamlWhere(file, d) + ": key 'distortion' must be a list of coefficients");
  }
  std::vector<double> coefficients;
  for (const auto& k : d)
    coefficients.push_back(yamlScalar<double>(file, k, "distortion", "a number"));
  return coefficients;
}

}  // namespace

std::optional<double> readCameraYamlDepthScale(const fs::path& file) {
  const YAML::Node root = loadCameraYaml(file);
  if (!root["depth_scale"]) return std::nullopt;
  return readDepthScale(file, root);
}

IntrinsicsSpec readCameraYaml(const fs::path& file) {
  const YAML::Node root = loadCameraYaml(file);
  static const std::set<std::string> kKnown = {
      "fx", "fy", "cx", "cy", "width", "height", "depth_scale", "distortion", "distortion_model"};
  for (const auto& kv : root) {
    // A key that is a list or a map ("{}: 519" , found by fuzz_camera_yaml) has no name.
    if (!kv.first.IsScalar())
      throw ConfigError(yamlWhere(file, kv.first) + ": a key must be a name (fx, fy, ...)");
    const auto key = kv.first.as<std::string>();
    if (!kKnown.contains(key)) {
      throw ConfigError(yamlWhere(file, kv.first) + ": unknown key '" + key +
                        "' (known: fx, fy, cx, cy, width, height, depth_scale, distortion, "
                        "distortion_model)");
    }
  }
  IntrinsicsSpec spec;
  spec.distortion = readDistortion(file, root);
  auto required = [&](const char* key) {
    if (!root[key]) throw ConfigError(where(file) + ": missing required key '" + key + "'");
    return yamlScalar<double>(file, root[key], key, "a number");
  };
  spec.camera.fx = required("fx");
  spec.camera.fy = required("fy");
  spec.camera.cx = required("cx");
  spec.camera.cy = required("cy");
  if (root["width"] || root["height"]) {
    if (!root["width"] || !root["height"]) {
      throw ConfigError(where(file) + ": 'width' and 'height' go together");
    }
    spec.camera.width = yamlScalar<int>(file, root["width"], "width", "an integer");
    spec.camera.height = yamlScalar<int>(file, root["height"], "height", "an integer");
    spec.has_size = true;
  }
  if (root["depth_scale"]) {
    spec.camera.depth_scale = readDepthScale(file, root);
    spec.has_depth_scale = true;
  }
  if (!spec.camera.isValid()) {
    throw ConfigError(where(file) + ": intrinsics must be positive (fx, fy, depth_scale)");
  }
  return spec;
}

void writeCameraYaml(const fs::path& file, const CameraIntrinsics& c) {
  std::ostringstream out;
  out.precision(12);
  out << "# Lintel camera intrinsics (docs/datasets.md)\n"
      << "width: " << c.width << "\nheight: " << c.height << "\nfx: " << c.fx << "\nfy: " << c.fy
      << "\ncx: " << c.cx << "\ncy: " << c.cy << "\ndepth_scale: " << c.depth_scale << "\n";
  writeTextAtomically(file, out.str());
}

IntrinsicsSpec parseIntrinsicsOption(const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size() || !std::isfinite(values.back())) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw ConfigError("--intrinsics: '" + item +
                        "' is not a number (expected fx,fy,cx,cy[,depth_scale])");
    }
  }
  if (values.size() != 4 && values.size() != 5) {
    throw ConfigError("--intrinsics: expected fx,fy,cx,cy[,depth_scale], got " +
                      std::to_string(values.size()) + " values");
  }
  IntrinsicsSpec spec;
  spec.camera.fx = values[0];
  spec.camera.fy = values[1];
  spec.camera.cx = values[2];
  spec.camera.cy = values[3];
  if (values.size() == 5) {
    spec.camera.depth_scale = values[4];
    spec.has_depth_scale = true;
  }
  if (!spec.camera.isValid())
    throw ConfigError("--intrinsics: fx, fy and depth_scale must be positive");
  return spec;
}

CameraIntrinsics readIntrinsicsMatrixFile(const fs::path& file) {
  const auto lines = readTokenLines(file);
  if (lines.size() != 3) {
    throw ParseError(where(file) + ": expected a 3 x 3 matrix (3 lines), found " +
                     std::to_string(lines.size()) + " lines");
  }
  double k[3][3];
  for (int r = 0; r < 3; ++r) {
    expectTokenCount(lines[r], 3, file, "k0 k1 k2");
    for (int c = 0; c < 3; ++c)
      k[r][c] = parseFiniteDouble(lines[r].tokens[c], file, lines[r].number, "matrix entry");
  }
  CameraIntrinsics cam;
  cam.fx = k[0][0];
  cam.fy = k[1][1];
  cam.cx = k[0][2];
  cam.cy = k[1][2];
  if (!cam.isValid() || std::abs(k[2][2] - 1.0) > 1e-9) {
    throw ParseError(where(file) + ": not an intrinsics matrix (positive fx, fy and K[2][2] = 1)");
  }
  return cam;
}

}  // namespace lintel::io
