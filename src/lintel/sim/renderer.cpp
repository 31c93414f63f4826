#include "lintel/sim/renderer.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <opencv2/imgproc.hpp>

#include "lintel/core/angles.hpp"
#include "lintel/sim/random.hpp"

namespace lintel::sim {

namespace {

// Streams of the counter-based random draws.
enum Stream : std::uint64_t { kRgb = 1, kBlob, kDoorMiss };

// ---- procedural textures ------------------------------------------------------------------

// A 32-bit integer hash of a lattice point (textures need speed, not statistical quality).
inline float lattice(int x, int y, int z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^
                    static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    static_cast<std::uint32_t>(z) * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

// Smooth 2D value noise in [0, 1] (4 lattice lookups).
float valueNoise(const Eigen::Vector2f& p) {
  const float fx = std::floor(p.x()), fy = std::floor(p.y());
  const int x = static_cast<int>(fx), y = static_cast<int>(fy);
  auto smooth = [](float t) { return t * t * (3.0f - 2.0f * t); };
  const float tx = smooth(p.x() - fx), ty = smooth(p.y() - fy);
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  return lerp(lerp(lattice(x, y, 0), lattice(x + 1, y, 0), tx),
              lerp(lattice(x, y + 1, 0), lattice(x + 1, y + 1, 0), tx), ty);
}

// Texture coordinates of a point on a surface: the two world axes across its normal's
// dominant axis (every box face of the simulator is close to axis-aligned or vertical).
Eigen::Vector2f surfaceCoords(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  const Eigen::Vector3f a = n.cwiseAbs();
  if (a.z() >= a.x() && a.z() >= a.y()) return {p.x(), p.y()};
  if (a.x() >= a.y()) return {p.y(), p.z()};
  return {p.x(), p.z()};
}

float fract(float x) { return x - std::floor(x); }

Eigen::Vector3f albedoAt(const Surface& s, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  const Eigen::Vector2f q = surfaceCoords(p, n);
  switch (s.material) {
    case Material::kPlaster: {
      const float k = 0.78f + 0.16f * valueNoise(q * 3.0f) + 0.12f * valueNoise(q * 23.0f);
      return s.albedo * k;
    }
    case Material::kFloor: {
      const float tx = fract(p.x() / 0.5f), ty = fract(p.y() / 0.5f);
      if (tx < 0.03f || ty < 0.03f) return s.albedo * 0.45f;  // grout
      const float tile = lattice(static_cast<int>(std::floor(p.x() / 0.5f)),
                                 static_cast<int>(std::floor(p.y() / 0.5f)), 7);
      return s.albedo * (0.7f + 0.3f * tile + 0.15f * valueNoise(q * 18.0f));
    }
    case Material::kCeiling:
      return s.albedo * (0.9f + 0.1f * valueNoise(q * 5.0f));
    case Material::kWood:
    case Material::kTable: {
      const float grain =
          0.5f + 0.5f * std::sin((p.x() + p.y()) * 45.0f + 8.0f * valueNoise(q * 2.0f));
      return s.albedo * (0.75f + 0.25f * grain);
    }
    case Material::kCabinet: {
      const bool seam = fract(p.z() / 0.45f) < 0.04f;
      return s.albedo * ((seam ? 0.5f : 0.85f) + 0.15f * valueNoise(q * 12.0f));
    }
    case Material::kPoster: {
      const Eigen::Vector3f q = p * 7.0f;
      const float a =
          lattice(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())),
                  static_cast<int>(std::floor(q.z())));
      return Eigen::Vector3f(s.albedo.x() * (0.4f + 0.6f * a), s.albedo.y() + 0.6f * (1 - a),
                             s.albedo.z() + 0.5f * a)
          .cwiseMin(1.0f);
    }
    case Material::kWhiteboard:
      return valueNoise(q * 9.0f) > 0.78f ? Eigen::Vector3f(0.15f, 0.2f, 0.45f) : s.albedo;
    case Material::kPaint:  // smooth: a flat tone with faint brush variation
      return s.albedo * (0.88f + 0.08f * valueNoise(q * 4.0f));
    case Material::kMetal:
      return s.albedo * (0.85f + 0.15f * valueNoise(q * 40.0f));
    case Material::kGlass:
      return s.albedo;
  }
  return s.albedo;
}

}  // namespace

Renderer::Renderer(const Scene& scene, const CameraIntrinsics& camera, const SensorOptions& sensor,
                   const SegmentationOptions& segmentation, std::uint64_t seed)
    : scene_(scene), camera_(camera), sensor_(sensor), segmentation_(segmentation), seed_(seed) {
  sensor_.validate();
  segmentation_.validate();
  // Invert the normal CDF by bisection once; 4096 levels resolve the tails to about 3.5 sigma.
  normal_quantiles_.resize(4096);
  for (int i = 0; i < 4096; ++i) {
    const double p = (i + 0.5) / 4096.0;
    double lo = -8.0, hi = 8.0;
    for (int k = 0; k < 60; ++k) {
      const double mid = (lo + hi) / 2;
      (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
    }
    normal_quantiles_[static_cast<std::size_t>(i)] = static_cast<float>((lo + hi) / 2);
  }
}

void Renderer::castRows(const Pose& T_world_cam, int row0, int row1, RenderedFrame& out) const {
  const Eigen::Matrix3f R = T_world_cam.linear().cast<float>();
  const Eigen::Vector3f o = T_world_cam.translation().cast<float>();
  const auto& surfaces = scene_.surfaces();
  const int width = camera_.width;
  alignas(32) float dx[8], dy[8], dz[8];
  int active[8];
  RayHit hits[8];
  for (int v = row0; v < row1; ++v) {
    for (int u0 = 0; u0 < width; u0 += 8) {
      for (int k = 0; k < 8; ++k) {
        const int u = u0 + k;
        active[k] = u < width;
        const Eigen::Vector3f d =
            R * Eigen::Vector3f(static_cast<float>((u - camera_.cx) / camera_.fx),
                                static_cast<float>((v - camera_.cy) / camera_.fy), 1.0f);
        dx[k] = d.x(), dy[k] = d.y(), dz[k] = d.z();
      }
      scene_.cast8(o, dx, dy, dz, active, hits);
      for (int k = 0; k < 8 && u0 + k < width; ++k) {
        const int u = u0 + k;
        const RayHit& h = hits[k];
        auto& bgr = out.rgb.at<cv::Vec3b>(v, u);
        if (!h.hit) {
          bgr = cv::Vec3b(0, 0, 0);
          out.depth.at<float>(v, u) = 0.0f;
          out.exact_depth.at<float>(v, u) = 0.0f;
          out.incidence_cosine.at<float>(v, u) = 0.0f;
          out.labels.at<std::uint8_t>(v, u) = 0;
          out.instances.at<std::uint16_t>(v, u) = 0;
          continue;
        }
        const Surface& s = surfaces[h.surface];
        const Eigen::Vector3f d(dx[k], dy[k], dz[k]);
        const Eigen::Vector3f p = o + h.t * d;
        const float cosine = std::abs(h.normal.dot(d)) / d.norm();
        // The ray's camera-frame z is 1, so the ray parameter is the depth. Glass returns nothing.
        const float z = s.material == Material::kGlass ? 0.0f : h.t;
        out.exact_depth.at<float>(v, u) = z;
        out.incidence_cosine.at<float>(v, u) = cosine;
        out.depth.at<float>(v, u) = z;
        const Eigen::Vector3f c =
            (albedoAt(s, p, h.normal) * (0.3f + 0.7f * cosine)).cwiseMin(1.0f) * 255.0f;
        bgr = cv::Vec3b(static_cast<std::uint8_t>(c.z()), static_cast<std::uint8_t>(c.y()),
                        static_cast<std::uint8_t>(c.x()));
        out.labels.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(s.cls);
        out.instances.at<std::uint16_t>(v, u) = s.instance;
      }
    }
  }
}

void Renderer::applyDepthNoise(std::size_t frame, RenderedFrame& out) const {
  const cv::Mat& exact = out.exact_depth;
  const cv::Mat& cosine = out.incidence_cosine;
  const int W = camera_.width, H = camera_.height;
  const float cos_grazing = static_cast<float>(std::cos(degToRad(sensor_.grazing_angle_deg)));
  const double bf = sensor_.baseline * camera_.fx;
  const std::uint64_t frame_key = hashKey(seed_, frame) << 20;
  tbb::parallel_for(tbb::blocked_range<int>(0, H, 16), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      for (int u = 0; u < W; ++u) {
        // One 64-bit draw per pixel: 12 bits each for the lateral offsets, the axial noise and
        // the edge dropout.
        const std::uint64_t bits = mix64(frame_key + static_cast<std::uint64_t>(v) * W + u);
        const float lateral = static_cast<float>(sensor_.lateral_sigma_px);
        // Lateral noise: read the depth of a nearby pixel.
        const int su = std::clamp(
            u + static_cast<int>(std::lround(lateral * gaussianFrom12Bits(bits))), 0, W - 1);
        const int sv = std::clamp(
            v + static_cast<int>(std::lround(lateral * gaussianFrom12Bits(bits >> 12))), 0, H - 1);
        float z = exact.at<float>(sv, su);
        if (z <= 0.0f || cosine.at<float>(sv, su) < cos_grazing) {
          out.depth.at<float>(v, u) = 0.0f;
          continue;
        }
        // Dropouts along depth discontinuities.
        bool edge = false;
        for (auto [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int nu = std::clamp(su + du, 0, W - 1), nv = std::clamp(sv + dv, 0, H - 1);
          edge |= std::abs(exact.at<float>(nv, nu) - z) > sensor_.edge_jump;
        }
        if (edge && static_cast<double>((bits >> 36) & 4095u) < sensor_.edge_dropout * 4096.0) {
          out.depth.at<float>(v, u) = 0.0f;
          continue;
        }
        const double dz = z - sensor_.axial_z0;
        double zn =
            z + (sensor_.axial_a + sensor_.axial_b * dz * dz) * gaussianFrom12Bits(bits >> 24);
        if (sensor_.disparity_step_px > 0.0 && zn > 0.0) {
          const double disparity = bf / zn;
          const double q =
              std::round(disparity / sensor_.disparity_step_px) * sensor_.disparity_step_px;
          zn = q > 0.0 ? bf / q : 0.0;
        }
        out.depth.at<float>(v, u) =
            (zn >= sensor_.min_depth && zn <= sensor_.max_depth) ? static_cast<float>(zn) : 0.0f;
      }
    }
  });
}

void Renderer::applyColorNoise(std::size_t frame, RenderedFrame& out) const {
  const int W = camera_.width, H = camera_.height;
  const float sigma = static_cast<float>(sensor_.rgb_sigma);
  const std::uint64_t frame_key = hashKey(seed_ ^ kRgb, frame) << 20;
  tbb::parallel_for(tbb::blocked_range<int>(0, H, 16), [&](const tbb::blocked_range<int>& rows) {
    for (int v = rows.begin(); v < rows.end(); ++v) {
      auto* px = out.rgb.ptr<cv::Vec3b>(v);
      for (int u = 0; u < W; ++u) {
        const std::uint64_t bits = mix64(frame_key + static_cast<std::uint64_t>(v) * W + u);
        for (int c = 0; c < 3; ++c) {
          const float value = px[u][c] + sigma * gaussianFrom12Bits(bits >> (12 * c));
          px[u][c] = static_cast<std::uint8_t>(std::clamp(value + 0.5f, 0.0f, 255.0f));
        }
      }
    }
  });
}

void Renderer::applySegmentationNoise(std::size_t frame, RenderedFrame& out) const {
  cv::Mat& labels = out.labels;
  // Doors missed by the segmenter: the whole door instance reads as wall in this frame.
  for (int v = 0; v < labels.rows; ++v) {
    for (int u = 0; u < labels.cols; ++u) {
      if (labels.at<std::uint8_t>(v, u) != static_cast<std::uint8_t>(SemanticClass::kDoor))
        continue;
      const std::uint16_t id = out.instances.at<std::uint16_t>(v, u);
      if (uniform01(hashKey(seed_ ^ kDoorMiss, frame, id)) < segmentation_.door_miss_rate) {
        labels.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(SemanticClass::kWall);
      }
    }
  }
  // Erosion: pixels near a class boundary become `other`.
  if (segmentation_.erosion_px > 0) {
    cv::Mat boundary = cv::Mat::zeros(labels.size(), CV_8UC1);
    for (int v = 0; v + 1 < labels.rows; ++v) {
      for (int u = 0; u + 1 < labels.cols; ++u) {
        const auto l = labels.at<std::uint8_t>(v, u);
        if (l != labels.at<std::uint8_t>(v, u + 1) || l != labels.at<std::uint8_t>(v + 1, u)) {
          boundary.at<std::uint8_t>(v, u) = 255;
        }
      }
    }
    const int k = 2 * segmentation_.erosion_px + 1;
    cv::dilate(boundary, boundary, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
    labels.setTo(static_cast<int>(SemanticClass::kOther), boundary);
  }
  // Misclassified blobs.
  for (int b = 0; b < segmentation_.blobs_per_frame; ++b) {
    const std::uint64_t key = hashKey(seed_ ^ kBlob, frame, static_cast<std::uint64_t>(b));
    const int cu = static_cast<int>(uniform01(key) * labels.cols);
    const int cv_ = static_cast<int>(uniform01(key + 1) * labels.rows);
    const int r = static_cast<int>(segmentation_.blob_radius_px * (0.5 + uniform01(key + 2)));
    const int cls = 1 + static_cast<int>(uniform01(key + 3) * (kSemanticClassCount - 1));
    cv::circle(labels, {cu, cv_}, r, cv::Scalar(cls), cv::FILLED);
  }
}

RenderedFrame Renderer::render(const Pose& T_world_cam, std::size_t frame_index) const {
  RenderedFrame out;
  render(T_world_cam, frame_index, out);
  return out;
}

void Renderer::render(const Pose& T_world_cam, std::size_t frame_index, RenderedFrame& out) const {
  const int W = camera_.width, H = camera_.height;
  out.rgb.create(H, W, CV_8UC3);
  out.depth.create(H, W, CV_32FC1);
  out.labels.create(H, W, CV_8UC1);
  out.instances.create(H, W, CV_16UC1);
  out.exact_depth.create(H, W, CV_32FC1);
  out.incidence_cosine.create(H, W, CV_32FC1);
  tbb::parallel_for(tbb::blocked_range<int>(0, H, 8), [&](const tbb::blocked_range<int>& rows) {
    castRows(T_world_cam, rows.begin(), rows.end(), out);
  });
  if (sensor_.enabled) {
    applyDepthNoise(frame_index, out);
    if (sensor_.rgb_sigma > 0.0) applyColorNoise(frame_index, out);
  }
  if (segmentation_.enabled) applySegmentationNoise(frame_index, out);
}

}  // namespace lintel::sim
