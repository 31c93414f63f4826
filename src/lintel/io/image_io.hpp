#pragma once
#include <filesystem>

#include <opencv2/core/mat.hpp>

namespace lintel::io {

/// Reads an 8-bit colour image (BGR). Throws IoError / ParseError naming the file.
cv::Mat readColorImage(const std::filesystem::path& file);

/// Reads a 16-bit single-channel depth image and converts it to metres (CV_32F). Raw 0 and
/// 65535 (7-Scenes' "no reading") become 0 = invalid.
cv::Mat readDepthImage(const std::filesystem::path& file, double depth_scale);

/// Reads an 8- or 16-bit single-channel image unchanged (labels, instances) as CV_16U.
cv::Mat readIndexImage(const std::filesystem::path& file);

/// Converts depth in metres (CV_32F) to 16-bit raw units; values beyond range become 0.
cv::Mat depthToRaw16(const cv::Mat& depth_m, double depth_scale);

/// Encodes `image` as PNG (compression 0..9) and writes it atomically.
void writePng(const std::filesystem::path& file, const cv::Mat& image, int compression = 1);

}  // namespace lintel::io
