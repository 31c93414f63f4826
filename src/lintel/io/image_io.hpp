#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core/mat.hpp>

namespace lintel::io {

/// How a 16-bit depth image's raw values become metres (docs/datasets.md).
enum class DepthEncoding {
  kLinear,   ///< raw / depth_scale: TUM, 3DMatch, 7-Scenes, most sensors' PNGs; 0 and 65535 invalid
  kSunRgbd,  ///< SUN RGB-D: bits rotated, millimetres = (raw >> 3) | (raw << 13); 0 invalid
  /// NYU Depth V2 raw frames: Kinect disparity in a PGM whose bytes are swapped,
  /// metres = 351.3 / (1092.5 - d) with d the byte-swapped value; 2047 (no data) invalid
  kNyuRaw,
};

/// "linear", "sun-rgbd" or "nyu-raw"; throws ConfigError naming the other words.
DepthEncoding parseDepthEncoding(const std::string& name);
/// The name parseDepthEncoding reads.
const char* toString(DepthEncoding encoding);

/// The largest PNG frame read, in pixels: 40 megapixels is beyond any depth sensor and above an
/// 8K colour frame. A bigger one (a 20,000 x 20,000 PNG is a few kB of zeros and 1.2 GB
/// decoded) is a ParseError naming the file and its size, before anything is decoded (so
/// `lintel map` skips such a frame like any unreadable one, or stops there with --strict). Other
/// formats keep OpenCV's own limit (2^30 pixels).
inline constexpr std::uint64_t kMaxImagePixels = 40'000'000;

/// Reads an 8-bit colour image (BGR). Throws IoError / ParseError naming the file.
cv::Mat readColorImage(const std::filesystem::path& file);

/// Reads a 16-bit single-channel depth image and converts it to metres (CV_32F). Linear: raw 0
/// and 65535 (7-Scenes' "no reading") become 0 = invalid, the rest raw / depth_scale; the other
/// encodings define their own units and ignore depth_scale.
cv::Mat readDepthImage(const std::filesystem::path& file, double depth_scale,
                       DepthEncoding encoding = DepthEncoding::kLinear);

/// Reads an 8- or 16-bit single-channel image unchanged (labels, instances) as CV_16U.
cv::Mat readIndexImage(const std::filesystem::path& file);

/// Converts depth in metres (CV_32F) to 16-bit raw units; values beyond range become 0.
cv::Mat depthToRaw16(const cv::Mat& depth_m, double depth_scale);

/// Encodes `image` as PNG (compression 0..9) and writes it atomically.
void writePng(const std::filesystem::path& file, const cv::Mat& image, int compression = 1);

}  // namespace lintel::io
