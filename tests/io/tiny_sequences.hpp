#pragma once
// Tiny sequences written by the tests themselves (8 x 6 pixels), each a known input.
#include <cstdio>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "../test_util.hpp"
#include "lintel/io/image_io.hpp"

namespace lintel::test {

inline std::string stamp(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

/// Depth of pixel (u, v) in frame k of the tiny sequences, metres.
inline float tinyDepth(int k, int u, int v) { return 1.0f + 0.1f * k + 0.01f * u + 0.001f * v; }

/// Writes frame k's colour and depth images (8 x 6, depth at TUM's 5000 per metre).
inline void writeTinyImages(const std::filesystem::path& rgb, const std::filesystem::path& depth,
                            int k, double depth_scale = 5000.0) {
  cv::Mat color(6, 8, CV_8UC3, cv::Scalar(10 * k, 20, 30));
  cv::Mat z(6, 8, CV_32FC1);
  for (int v = 0; v < 6; ++v)
    for (int u = 0; u < 8; ++u) z.at<float>(v, u) = tinyDepth(k, u, v);
  io::writePng(rgb, color);
  io::writePng(depth, io::depthToRaw16(z, depth_scale));
}

/// A TUM folder with `n` frames: colour at t = 1 + k / 10, depth 5 ms later, ground truth every
/// 10 ms with tx = t.
inline void writeTinyTum(const std::filesystem::path& dir, int n) {
  std::string rgb = "# rgb\n", depth = "# depth\n", gt = "# gt\n";
  for (int k = 0; k < n; ++k) {
    const double t = 1.0 + k / 10.0;
    const std::string rs = stamp(t), ds = stamp(t + 0.005);
    writeTinyImages(dir / "rgb" / (rs + ".png"), dir / "depth" / (ds + ".png"), k);
    rgb += rs + " rgb/" + rs + ".png\n";
    depth += ds + " depth/" + ds + ".png\n";
  }
  for (int i = 0; i <= n * 10; ++i) {
    const double t = 1.0 + i / 100.0;
    gt += stamp(t) + " " + std::to_string(t) + " 0 0 0 0 0 1\n";
  }
  writeText(dir / "rgb.txt", rgb);
  writeText(dir / "depth.txt", depth);
  writeText(dir / "groundtruth.txt", gt);
}

inline std::string poseMatrixText(double tx) {
  return "1 0 0 " + std::to_string(tx) + "\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";
}

/// A 3DMatch-style frame folder with `n` frames (depth in millimetres) and K.
inline void writeTinyFrameFolder(const std::filesystem::path& frames_dir, int n) {
  for (int k = 0; k < n; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%06d", 100 + k);
    writeTinyImages(frames_dir / (std::string(name) + ".color.png"),
                    frames_dir / (std::string(name) + ".depth.png"), k, 1000.0);
    writeText(frames_dir / (std::string(name) + ".pose.txt"), poseMatrixText(0.5 * k));
  }
}

}  // namespace lintel::test
