#include "lintel/io/png_check.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <set>
#include <string>

#include "lintel/core/error.hpp"

namespace lintel::io {

namespace {

constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// Slice-by-4 tables: the check runs on every frame, so it should cost little beside decoding.
struct CrcTables {
  std::array<std::array<std::uint32_t, 256>, 4> t{};
  CrcTables() {
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[0][n] = c;
    }
    for (std::uint32_t n = 0; n < 256; ++n) {
      for (std::size_t s = 1; s < 4; ++s) t[s][n] = (t[s - 1][n] >> 8) ^ t[0][t[s - 1][n] & 0xFF];
    }
  }
};

std::uint32_t bigEndian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

bool isLetter(unsigned char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

// Bit depths PNG allows for each colour type (PNG spec, table 11.1).
bool validDepthForColour(int depth, int colour) {
  switch (colour) {
    case 0:
      return depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
    case 3:
      return depth == 1 || depth == 2 || depth == 4 || depth == 8;
    case 2:
    case 4:
    case 6:
      return depth == 8 || depth == 16;
    default:
      return false;
  }
}

class PngChecker {
 public:
  PngChecker(const std::vector<unsigned char>& bytes, const std::filesystem::path& file)
      : bytes_(bytes), file_(file) {}

  void run() const {
    if (!hasPngSignature(bytes_)) fail("corrupt", "no PNG signature");
    std::size_t at = kSignature.size();
    bool seen_idat = false;
    for (int index = 0;; ++index) {
      const std::string type = checkChunk(at, index, seen_idat);
      seen_idat = seen_idat || type == "IDAT";
      at += 12 + bigEndian32(&bytes_[at]);
      if (type == "IEND") break;
    }
    if (!seen_idat) fail("corrupt", "no IDAT chunk (no image data)");
  }

 private:
  inline static const std::set<std::string> kCritical = {"IHDR", "PLTE", "IDAT", "IEND"};

  // Checks the chunk at byte `at` (the index-th) and returns its type.
  std::string checkChunk(std::size_t at, int index, bool seen_idat) const {
    if (at + 8 > bytes_.size()) {
      fail("truncated", "ends at byte " + std::to_string(bytes_.size()) + ", before IEND");
    }
    const std::uint32_t length = bigEndian32(&bytes_[at]);
    const unsigned char* type_bytes = &bytes_[at + 4];
    const std::string type(type_bytes, type_bytes + 4);
    const std::string chunk = "chunk '" + printable(type) + "' at byte " + std::to_string(at);
    if (!std::all_of(type.begin(), type.end(),
                     [](char c) { return isLetter(static_cast<unsigned char>(c)); })) {
      fail("corrupt", chunk + " has no valid type");
    }
    if (length > 0x7FFFFFFFu) fail("corrupt", chunk + " has an impossible length");
    if (at + 12 + length > bytes_.size()) {
      fail("truncated", chunk + " runs past the end of the file");
    }
    const unsigned char* data = &bytes_[at + 8];
    if (crc32(type_bytes, 4 + length) != bigEndian32(data + length)) {
      fail("corrupt", chunk + ": CRC mismatch");
    }
    if (index == 0 && type != "IHDR") fail("corrupt", "the first chunk is not IHDR");
    if (type == "IHDR") checkHeader(data, length, chunk, index);
    if (type == "IDAT" && !seen_idat && length >= 2 && !isZlibHeader(data[0], data[1])) {
      fail("corrupt", chunk + ": the image data does not start a zlib stream");
    }
    if (std::isupper(static_cast<unsigned char>(type[0])) && !kCritical.contains(type)) {
      fail("corrupt", chunk + " is an unknown critical chunk");
    }
    return type;
  }

  // RFC 1950: deflate (method 8) with a window of at most 32 KB, and a check of the two bytes.
  static bool isZlibHeader(unsigned char cmf, unsigned char flg) {
    return (cmf & 0x0F) == 8 && (cmf >> 4) <= 7 && (cmf * 256 + flg) % 31 == 0;
  }

  void checkHeader(const unsigned char* data, std::uint32_t length, const std::string& chunk,
                   int index) const {
    if (index != 0) fail("corrupt", chunk + ": a second IHDR");
    if (length != 13) {
      fail("corrupt", chunk + ": IHDR is " + std::to_string(length) + " bytes, not 13");
    }
    const std::uint32_t width = bigEndian32(data), height = bigEndian32(data + 4);
    if (width == 0 || height == 0 || width > 0x7FFFFFFFu || height > 0x7FFFFFFFu) {
      fail("corrupt",
           chunk + ": image size " + std::to_string(width) + " x " + std::to_string(height));
    }
    if (!validDepthForColour(data[8], data[9]) || data[10] != 0 || data[11] != 0 || data[12] > 1) {
      fail("corrupt", chunk + ": invalid bit depth, colour type, compression, filter or interlace");
    }
  }

  static std::string printable(const std::string& type) {
    std::string out;
    for (char c : type) out.push_back(isLetter(static_cast<unsigned char>(c)) ? c : '?');
    return out;
  }

  [[noreturn]] void fail(const char* kind, const std::string& what) const {
    throw ParseError(where(file_) + ": not a readable image: " + kind + " PNG: " + what);
  }

  const std::vector<unsigned char>& bytes_;
  const std::filesystem::path& file_;
};

}  // namespace

std::uint32_t crc32(const unsigned char* data, std::size_t size, std::uint32_t crc) {
  static const CrcTables tables;
  const auto& t = tables.t;
  crc = ~crc;
  for (; size >= 4; size -= 4, data += 4) {
    crc ^= std::uint32_t{data[0]} | (std::uint32_t{data[1]} << 8) | (std::uint32_t{data[2]} << 16) |
           (std::uint32_t{data[3]} << 24);
    crc = t[3][crc & 0xFF] ^ t[2][(crc >> 8) & 0xFF] ^ t[1][(crc >> 16) & 0xFF] ^ t[0][crc >> 24];
  }
  for (; size > 0; --size, ++data) crc = t[0][(crc ^ *data) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

bool hasPngSignature(const std::vector<unsigned char>& bytes) {
  return bytes.size() >= kSignature.size() &&
         std::memcmp(bytes.data(), kSignature.data(), kSignature.size()) == 0;
}

void checkPngStructure(const std::vector<unsigned char>& bytes, const std::filesystem::path& file) {
  PngChecker(bytes, file).run();
}

std::pair<std::uint32_t, std::uint32_t> pngDimensions(const std::vector<unsigned char>& bytes) {
  // The signature (8 bytes), IHDR's length and type (8), then width and height.
  return {bigEndian32(bytes.data() + 16), bigEndian32(bytes.data() + 20)};
}

}  // namespace lintel::io
