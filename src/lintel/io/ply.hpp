#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

namespace lintel::io {

/// A coloured, labelled point cloud as Lintel writes it.
struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::array<std::uint8_t, 3>> colors;  ///< RGB, one per point (or empty)
  std::vector<std::uint16_t> labels;                ///< one per point (or empty)
};

/// Writes a binary little-endian PLY with x, y, z (float), red, green, blue (uchar) and label
/// (ushort) properties, atomically. Colours and labels are written when present.
void writePly(const std::filesystem::path& file, const PointCloud& cloud);

/// Reads back what writePly writes (binary little-endian, the same properties).
PointCloud readPly(const std::filesystem::path& file);

}  // namespace lintel::io
