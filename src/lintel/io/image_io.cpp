#include "lintel/io/image_io.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <vector>

#include <spdlog/spdlog.h>
#include <unistd.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"
#include "lintel/io/png_check.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {

// libpng, inside OpenCV, prints "libpng error: ..." and "libpng warning: ..." on stderr, and
// OpenCV offers no way to set its callbacks. checkPngStructure turns truncated and corrupt files
// away before; what it cannot see (compressed data that is wrong under valid CRCs) still reaches
// libpng, so stderr is captured around the decode and what libpng said joins Lintel's message.
// Decodes are serialised: fd 2 is the process's.
class StderrCapture {
 public:
  StderrCapture() : lock_(mutex()), file_(std::tmpfile()) {
    std::fflush(stderr);
    saved_ = file_ ? ::dup(STDERR_FILENO) : -1;
    if (saved_ >= 0 && ::dup2(::fileno(file_), STDERR_FILENO) < 0) restore();
  }
  ~StderrCapture() {
    restore();
    if (file_) std::fclose(file_);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  /// Restores stderr and returns what was written to it, its lines joined by "; ".
  std::string finish() {
    restore();
    if (!file_) return "";
    std::string text, line;
    std::rewind(file_);
    for (int c; (c = std::fgetc(file_)) != EOF;) {
      if (c != '\n') {
        line.push_back(static_cast<char>(c));
        continue;
      }
      if (!line.empty()) text += (text.empty() ? "" : "; ") + line;
      line.clear();
    }
    if (!line.empty()) text += (text.empty() ? "" : "; ") + line;
    return text;
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  std::lock_guard<std::mutex> lock_;
  std::FILE* file_;
  int saved_ = -1;
};

cv::Mat imdecodeOrEmpty(const std::vector<unsigned char>& bytes, int flags) {
  try {
    return bytes.empty() ? cv::Mat() : cv::imdecode(bytes, flags);
  } catch (const cv::Exception&) {
    return {};
  }
}

// Decoding from memory lets us tell "missing" from "corrupt" and keeps OpenCV's own messages out.
cv::Mat decodeFile(const fs::path& file, int flags) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw IoError(where(file) + ": image file not found");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(where(file) + ": cannot open image");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (!hasPngSignature(bytes)) {
    cv::Mat image = imdecodeOrEmpty(bytes, flags);
    if (image.empty())
      throw ParseError(where(file) + ": not a readable image (corrupt or truncated)");
    return image;
  }
  checkPngStructure(bytes, file);
  // A few kB of PNG can hold an image of gigabytes: the size is checked before decoding.
  const auto [width, height] = pngDimensions(bytes);
  if (static_cast<std::uint64_t>(width) * height > kMaxImagePixels) {
    throw ParseError(where(file) + ": the image is " + std::to_string(width) + " x " +
                    std::to_string(height) + " pixels; Lintel reads frames of at most " +
                    std::to_string(kMaxImagePixels / 1000000) + " megapixels");
  }
  StderrCapture capture;
  cv::Mat image = imdecodeOrEmpty(bytes, flags);
  const std::string libpng_said = capture.finish();
  if (image.empty()) {
    throw ParseError(where(file) + ": not a readable image: corrupt PNG data" +
                     (libpng_said.empty() ? "" : " (" + libpng_said + ")"));
  }
  if (!libpng_said.empty()) spdlog::warn("{}: {}", where(file), libpng_said);
  return image;
}

std::string describe(const cv::Mat& m) {
  return std::to_string(m.channels()) + "-channel " + (m.depth() == CV_16U ? "16-bit" : "8-bit");
}
}  // namespace

cv::Mat readColorImage(const fs::path& file) {
  cv::Mat image = decodeFile(file, cv::IMREAD_COLOR);
  if (image.type() != CV_8UC3) throw ParseError(where(file) + ": expected an 8-bit colour image");
  return image;
}

DepthEncoding parseDepthEncoding(const std::string& name) {
  for (const DepthEncoding e :
       {DepthEncoding::kLinear, DepthEncoding::kSunRgbd, DepthEncoding::kNyuRaw}) {
    if (name == toString(e)) return e;
  }
  throw ConfigError("unknown depth encoding '" + name +
                    "'; the encodings are linear, sun-rgbd, nyu-raw");
}

const char* toString(DepthEncoding encoding) {
  switch (encoding) {
    case DepthEncoding::kLinear:
      return "linear";
    case DepthEncoding::kSunRgbd:
      return "sun-rgbd";
    case DepthEncoding::kNyuRaw:
      return "nyu-raw";
  }
  return "linear";
}

cv::Mat readDepthImage(const fs::path& file, double depth_scale, DepthEncoding encoding) {
  cv::Mat raw = decodeFile(file, cv::IMREAD_UNCHANGED);
  if (raw.type() != CV_16UC1) {
    throw ParseError(where(file) + ": expected a 16-bit single-channel depth image, found " +
                     describe(raw));
  }
  cv::Mat depth(raw.size(), CV_32FC1);
  auto convert = [&](auto metres) {  // one loop per encoding: the linear one stays as fast
    for (int r = 0; r < raw.rows; ++r) {
      const auto* in = raw.ptr<std::uint16_t>(r);
      float* out = depth.ptr<float>(r);
      for (int c = 0; c < raw.cols; ++c) out[c] = metres(in[c]);
    }
  };
  const float inv_scale = static_cast<float>(1.0 / depth_scale);
  switch (encoding) {
    case DepthEncoding::kLinear:
      convert([inv_scale](std::uint16_t d) {
        return (d == 0 || d == 0xFFFF) ? 0.0f : static_cast<float>(d) * inv_scale;
      });
      break;
    case DepthEncoding::kSunRgbd:
      convert([](std::uint16_t d) {
        const auto mm = static_cast<std::uint16_t>((d >> 3) | (d << 13));
        return mm == 0 ? 0.0f : static_cast<float>(mm) * 0.001f;
      });
      break;
    case DepthEncoding::kNyuRaw:
      convert([](std::uint16_t d) {
        // The PGM is read big-endian, as the format says; NYU wrote it little-endian.
        const auto k = static_cast<std::uint16_t>((d >> 8) | (d << 8));
        return k >= 1092 ? 0.0f : static_cast<float>(351.3 / (1092.5 - k));  // 2047: no data
      });
      break;
  }
  return depth;
}

cv::Mat readIndexImage(const fs::path& file) {
  cv::Mat raw = decodeFile(file, cv::IMREAD_UNCHANGED);
  if (raw.channels() != 1 || (raw.depth() != CV_8U && raw.depth() != CV_16U)) {
    throw ParseError(where(file) + ": expected an 8- or 16-bit single-channel label image, found " +
                     describe(raw));
  }
  if (raw.depth() == CV_16U) return raw;
  cv::Mat wide;
  raw.convertTo(wide, CV_16U);
  return wide;
}

cv::Mat depthToRaw16(const cv::Mat& depth_m, double depth_scale) {
  CV_Assert(depth_m.type() == CV_32FC1);
  cv::Mat raw(depth_m.size(), CV_16UC1);
  for (int r = 0; r < depth_m.rows; ++r) {
    const float* in = depth_m.ptr<float>(r);
    auto* out = raw.ptr<std::uint16_t>(r);
    for (int c = 0; c < depth_m.cols; ++c) {
      const double v = static_cast<double>(in[c]) * depth_scale + 0.5;
      out[c] = (in[c] > 0.0f && v < 65535.0) ? static_cast<std::uint16_t>(v) : 0;
    }
  }
  return raw;
}

void writePng(const fs::path& file, const cv::Mat& image, int compression) {
  std::vector<unsigned char> bytes;
  // zlib's RLE strategy: on these images it is both the fastest and the smallest at level 1
  // (bench/sim: 28 ms and 0.71 MB for a frame's four PNGs, against 38 ms and 0.78 MB).
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, compression,
                                   cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_RLE};
  if (!cv::imencode(".png", image, bytes, params)) {
    throw IoError(where(file) + ": PNG encoding failed");
  }
  writeBytesAtomically(file, bytes);
}

}  // namespace lintel::io
