#include "lintel/io/ply.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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

namespace {

// The header of a PLY file as writePly writes it: "ply", binary little-endian, one vertex
// element with float x y z, then optionally uchar red green blue, then optionally ushort label.
struct PlyHeader {
  std::size_t vertices = 0;
  bool has_color = false, has_label = false;
  std::size_t recordBytes() const { return 12 + (has_color ? 3 : 0) + (has_label ? 2 : 0); }
};

PlyHeader readPlyHeader(std::istream& in, const fs::path& file) {
  const std::vector<std::string> expected_properties{
      "float x", "float y", "float z", "uchar red", "uchar green", "uchar blue", "ushort label"};
  PlyHeader h;
  std::vector<std::string> properties;
  bool format = false, element = false;
  std::string line;
  std::size_t number = 0;
  // A header line quoted in an error: cut short (a fuzzed line can be kilobytes long), and bytes
  // that are not printable ASCII written as \xNN, so that the error stays one clean line.
  auto quoted = [](const std::string& text) {
    std::string out = "'";
    for (std::size_t i = 0; i < text.size() && i < 60; ++i) {
      const auto c = static_cast<unsigned char>(text[i]);
      if (c >= 0x20 && c < 0x7f) {
        out += static_cast<char>(c);
      } else {
        constexpr const char* kHex = "0123456789abcdef";
        out += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
      }
    }
    return out + (text.size() > 60 ? "...'" : "'");
  };
  auto fail = [&](const std::string& what) {
    throw ParseError(where(file) + ":" + std::to_string(number) + ": " + what);
  };
  constexpr std::size_t kMaxHeaderLine = 4096;  // a header line longer than this is no header
  while (std::getline(in, line)) {
    ++number;
    if (line.size() > kMaxHeaderLine) fail("a header line of more than 4096 bytes");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1) {
      if (line != "ply") fail("not a PLY file (it does not start with 'ply')");
      continue;
    }
    if (line == "end_header") break;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (line != "format binary_little_endian 1.0")
        fail("only binary little-endian PLY is read, not " + quoted(line));
      format = true;
    } else if (keyword == "element") {
      std::string name, count, rest;
      words >> name >> count >> rest;
      if (element || name != "vertex" || !rest.empty())
        fail("only one 'element vertex N' is read, not " + quoted(line));
      if (count.empty() || count.size() > 12 || count.find_first_not_of("0123456789") != std::string::npos)
        fail("the vertex count must be a whole number below 10^12, got " + quoted(count));
      h.vertices = std::stoull(count);
      element = true;
    } else if (keyword == "property") {
      if (!element) fail("a property before 'element vertex N'");
      std::string type, name, rest;
      words >> type >> name >> rest;
      if (name.empty() || !rest.empty()) fail("a property is 'property TYPE NAME', not " + quoted(line));
      properties.push_back(type + " " + name);
    } else {
      fail("unknown header line " + quoted(line));
    }
  }
  if (number == 0) throw ParseError(where(file) + ": empty file, not a PLY file");
  if (line != "end_header") fail("the header has no end_header");
  if (!element) fail("the header has no 'element vertex N'");
  if (!format) throw ParseError(where(file) + ": only binary little-endian PLY is read (no format line)");
  // x y z, then red green blue or not, then label or not: what writePly writes.
  const std::size_t n = properties.size();
  h.has_color = n >= 6 && properties[3] == "uchar red";
  h.has_label = !properties.empty() && properties.back() == "ushort label";
  std::vector<std::string> want(expected_properties.begin(), expected_properties.begin() + 3);
  if (h.has_color) want.insert(want.end(), expected_properties.begin() + 3, expected_properties.begin() + 6);
  if (h.has_label) want.push_back(expected_properties.back());
  if (properties != want)
    throw ParseError(where(file) + ": vertex properties must be float x y z, then uchar red green "
                     "blue, then ushort label (as Lintel writes them)");
  return h;
}

}  // namespace

PointCloud readPly(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(where(file) + ": cannot open PLY file");
  const PlyHeader h = readPlyHeader(in, file);
  // The count must fit in what the file holds before anything is allocated for it. A pipe has no
  // size: its points are read as they come, the vectors growing with them.
  std::error_code ec;
  const bool regular = fs::is_regular_file(file, ec);
  if (regular) {
    in.clear();  // a header that ends the file leaves eofbit set
    const auto data_start = in.tellg();
    in.seekg(0, std::ios::end);
    const auto data_bytes = static_cast<std::size_t>(in.tellg() - data_start);
    in.seekg(data_start);
    if (h.vertices > data_bytes / h.recordBytes())
      throw ParseError(where(file) + ": truncated PLY data (" + std::to_string(h.vertices) +
                       " points expected, " + std::to_string(data_bytes) + " bytes after the header)");
  }
  PointCloud cloud;
  if (regular) {  // the count was checked against the file's size
    cloud.points.reserve(h.vertices);
    if (h.has_color) cloud.colors.reserve(h.vertices);
    if (h.has_label) cloud.labels.reserve(h.vertices);
  }
  for (std::size_t i = 0; i < h.vertices && in; ++i) {
    Eigen::Vector3f p;
    std::array<std::uint8_t, 3> rgb{};
    std::uint16_t label = 0;
    in.read(reinterpret_cast<char*>(p.data()), 12);
    if (h.has_color) in.read(reinterpret_cast<char*>(rgb.data()), 3);
    if (h.has_label) in.read(reinterpret_cast<char*>(&label), 2);
    if (!in) break;
    cloud.points.push_back(p);
    if (h.has_color) cloud.colors.push_back(rgb);
    if (h.has_label) cloud.labels.push_back(label);
  }
  if (cloud.points.size() != h.vertices)
    throw ParseError(where(file) + ": truncated PLY data (" + std::to_string(h.vertices) +
                     " points expected)");
  return cloud;
}

}  // namespace lintel::io
