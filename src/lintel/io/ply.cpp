#include "lintel/io/ply.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

void writePly(const fs::path& file, const PointCloud& cloud) {
  const std::size_t n = cloud.points.size();
  const bool has_color = !cloud.colors.empty();
  const bool has_label = !cloud.labels.empty();
  if ((has_color && cloud.colors.size() != n) || (has_label && cloud.labels.size() != n)) {
    throw DataError(where(file) + ": point, colour and label counts differ");
  }
  writeFileAtomically(file, [&](std::ostream& out) {
    out << "ply\nformat binary_little_endian 1.0\ncomment written by Lintel\n"
        << "element vertex " << n << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (has_color) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    if (has_label) out << "property ushort label\n";
    out << "end_header\n";
    // x86-64 and every platform Lintel targets are little-endian, so fields are written as is.
    std::vector<char> record(12 + (has_color ? 3 : 0) + (has_label ? 2 : 0));
    for (std::size_t i = 0; i < n; ++i) {
      char* p = record.data();
      std::memcpy(p, cloud.points[i].data(), 12);
      p += 12;
      if (has_color) {
        std::memcpy(p, cloud.colors[i].data(), 3);
        p += 3;
      }
      if (has_label) std::memcpy(p, &cloud.labels[i], 2);
      out.write(record.data(), static_cast<std::streamsize>(record.size()));
    }
  });
}

PointCloud readPly(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(where(file) + ": cannot open PLY file");
  std::string line;
  std::size_t n = 0;
  bool has_color = false, has_label = false, binary = false;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line == "end_header") break;
    std::istringstream words(line);
    std::string w, type, name;
    words >> w;
    if (w == "format") binary = line.find("binary_little_endian") != std::string::npos;
    if (w == "element") {
      words >> type >> n;
    }
    if (w == "property") {
      words >> type >> name;
      has_color |= name == "red";
      has_label |= name == "label";
    }
  }
  if (!binary) throw ParseError(where(file) + ": only binary little-endian PLY is read");
  PointCloud cloud;
  cloud.points.resize(n);
  if (has_color) cloud.colors.resize(n);
  if (has_label) cloud.labels.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    in.read(reinterpret_cast<char*>(cloud.points[i].data()), 12);
    if (has_color) in.read(reinterpret_cast<char*>(cloud.colors[i].data()), 3);
    if (has_label) in.read(reinterpret_cast<char*>(&cloud.labels[i]), 2);
  }
  if (!in)
    throw ParseError(where(file) + ": truncated PLY data (" + std::to_string(n) +
                     " points expected)");
  return cloud;
}

}  // namespace lintel::io
