#include "lintel/perception/segmenter.hpp"

#include <fstream>
#include <string>

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "lintel/core/error.hpp"

namespace lintel::perception {

// The network and the buffers of one run, kept from keyframe to keyframe: allocating these
// megabytes afresh for every image cost more than the 1x1 test model itself (page faults).
struct Segmenter::Net {
  cv::dnn::Net net;
  cv::Mat resized, image, blob, output, classes;
};

namespace {

// OpenCV's own message, without its source location and on one line.
std::string openCvReason(const cv::Exception& e) {
  std::string reason = e.err.empty() ? std::string(e.what()) : e.err;
  for (char& c : reason) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return reason;
}

std::string shapeText(const cv::Mat& m) {
  std::string s;
  for (int i = 0; i < m.dims; ++i) s += (i ? "x" : "") + std::to_string(m.size[i]);
  return s;
}

cv::dnn::Net readOnnx(const std::filesystem::path& model) {
  if (!std::ifstream(model, std::ios::binary)) {
    throw IoError(where(model) + ": cannot open the model file");
  }
  try {
    cv::dnn::Net net = cv::dnn::readNetFromONNX(model.string());
    if (net.empty())
      throw ParseError(where(model) + ": OpenCV read no network from this ONNX file");
    return net;
  } catch (const cv::Exception& e) {
    throw ParseError(where(model) + ": not an ONNX model OpenCV's DNN module can read (" +
                     openCvReason(e) + ")");
  }
}

}  // namespace

Segmenter::Segmenter(io::SegmenterSpec spec)
    : spec_(std::move(spec)), net_(std::make_unique<Net>()) {
  net_->net = readOnnx(spec_.model);
  const cv::Mat blank(spec_.input_height, spec_.input_width, CV_8UC3, cv::Scalar::all(0));
  checkOutput(forward(inputBlob(blank)));
}

Segmenter::~Segmenter() = default;

cv::Mat Segmenter::labels(const cv::Mat& bgr, cv::Size size) {
  CV_Assert(bgr.type() == CV_8UC3);
  ++invocations_;
  const cv::Mat classes = modelClasses(forward(inputBlob(bgr)));
  cv::Mat out;
  cv::resize(classes, out, size, 0, 0, cv::INTER_NEAREST);
  return out;
}

// (pixel - mean) * scale per model channel, resized to the input size, as a 1x3xHxW blob.
cv::Mat Segmenter::inputBlob(const cv::Mat& bgr) {
  cv::Mat& resized = net_->resized;
  cv::Mat& image = net_->image;
  cv::resize(bgr, resized, cv::Size(spec_.input_width, spec_.input_height), 0, 0, cv::INTER_LINEAR);
  if (spec_.rgb) cv::cvtColor(resized, resized, cv::COLOR_BGR2RGB);
  resized.convertTo(image, CV_32FC3);
  const auto& m = spec_.mean;
  const auto& s = spec_.scale;
  cv::subtract(image, cv::Scalar(m[0], m[1], m[2]), image);
  cv::multiply(image, cv::Scalar(s[0], s[1], s[2]), image);
  cv::dnn::blobFromImage(image, net_->blob);
  return net_->blob;
}

cv::Mat Segmenter::forward(const cv::Mat& blob) {
  try {
    net_->net.setInput(blob);
    net_->net.forward(net_->output);
    return net_->output;
  } catch (const cv::Exception& e) {
    throw ConfigError(where(spec_.file) + ": the model " + spec_.model.filename().string() +
                      " does not run on a " + std::to_string(spec_.input_width) + " x " +
                      std::to_string(spec_.input_height) +
                      " input (input_width, input_height): " + openCvReason(e));
  }
}

void Segmenter::checkOutput(const cv::Mat& output) const {
  const bool nchw = spec_.layout == io::ScoreLayout::kNchw;
  const std::string model = spec_.model.filename().string();
  const std::string layout = nchw ? "nchw" : "nhwc";
  if (output.dims != 4 || output.size[0] != 1 || output.type() != CV_32F) {
    throw ConfigError(where(spec_.file) + ": key 'output_layout': the model " + model +
                      " outputs a " + shapeText(output) +
                      " tensor, not one image's class scores (1 x C x H x W or 1 x H x W x C)");
  }
  const int classes = nchw ? output.size[1] : output.size[3];
  if (classes != spec_.num_classes) {
    throw ConfigError(where(spec_.file) + ": key 'num_classes' is " +
                      std::to_string(spec_.num_classes) + " but the model " + model + " outputs " +
                      std::to_string(classes) + " classes (output " + shapeText(output) +
                      ", output_layout " + layout + ")");
  }
}

// The argmax over the class axis (ties go to the lower class), mapped to Lintel's classes.
cv::Mat Segmenter::modelClasses(const cv::Mat& output) const {
  const bool nchw = spec_.layout == io::ScoreLayout::kNchw;
  const int rows = nchw ? output.size[2] : output.size[1];
  const int cols = nchw ? output.size[3] : output.size[2];
  const int n = spec_.num_classes;
  const auto* scores = output.ptr<float>();
  const std::size_t plane = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  cv::Mat& out = net_->classes;
  out.create(rows, cols, CV_8UC1);
  for (std::size_t p = 0; p < plane; ++p) {
    // NCHW: class c of pixel p at c * plane + p; NHWC: at p * n + c.
    const std::size_t base = nchw ? p : p * static_cast<std::size_t>(n);
    const std::size_t step = nchw ? plane : 1;
    int best = 0;
    for (int c = 1; c < n; ++c) {
      if (scores[base + static_cast<std::size_t>(c) * step] >
          scores[base + static_cast<std::size_t>(best) * step])
        best = c;
    }
    out.data[p] = static_cast<std::uint8_t>(spec_.classes[static_cast<std::size_t>(best)]);
  }
  return out;
}

}  // namespace lintel::perception
