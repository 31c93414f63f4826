#include "lintel/tracking/dense.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace lintel::tracking {

OrganisedCloud OrganisedCloud::fromDepth(const cv::Mat& depth, const CameraIntrinsics& camera,
                                         double min_depth, double max_depth, double edge_ratio) {
  OrganisedCloud c;
  c.width_ = depth.cols / 2;
  c.height_ = depth.rows / 2;
  // Half-resolution cell (i, j) covers pixels 2i, 2i + 1: its centre is at 2i + 0.5.
  c.camera_ = camera;
  c.camera_.width = c.width_;
  c.camera_.height = c.height_;
  c.camera_.fx = camera.fx / 2.0;
  c.camera_.fy = camera.fy / 2.0;
  c.camera_.cx = (camera.cx - 0.5) / 2.0;
  c.camera_.cy = (camera.cy - 0.5) / 2.0;
  c.points_.assign(static_cast<std::size_t>(c.width_) * c.height_, Eigen::Vector3f::Zero());
  c.normals_.assign(c.points_.size(), Eigen::Vector3f::Zero());
  const float zmin = static_cast<float>(min_depth), zmax = static_cast<float>(max_depth);
  for (int v = 0; v < c.height_; ++v) {
    const float* r0 = depth.ptr<float>(2 * v);
    const float* r1 = depth.ptr<float>(2 * v + 1);
    for (int u = 0; u < c.width_; ++u) {
      const float z[4] = {r0[2 * u], r0[2 * u + 1], r1[2 * u], r1[2 * u + 1]};
      float lo = z[0], hi = z[0], sum = 0.0f;
      bool ok = true;
      for (float zi : z) {
        ok &= zi >= zmin && zi <= zmax;
        lo = std::min(lo, zi);
        hi = std::max(hi, zi);
        sum += zi;
      }
      if (!ok) continue;
      const float mean = 0.25f * sum;
      if (hi - lo > static_cast<float>(edge_ratio) * mean) continue;
      c.points_[c.index(u, v)] = c.camera_.backProject(u, v, mean).cast<float>();
      ++c.valid_points_;
    }
  }
  return c;
}

void OrganisedCloud::computeNormals(double edge_ratio) {
  constexpr int kStep = 2;
  const float ratio = static_cast<float>(edge_ratio) * kStep;
  auto continuous = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    return b.z() > 0.0f && std::abs(a.z() - b.z()) <= ratio * a.z();
  };
  for (int v = kStep; v < height_ - kStep; ++v) {
    for (int u = kStep; u < width_ - kStep; ++u) {
      const Eigen::Vector3f& p = points_[index(u, v)];
      if (!(p.z() > 0.0f)) continue;
      const Eigen::Vector3f& l = points_[index(u - kStep, v)];
      const Eigen::Vector3f& r = points_[index(u + kStep, v)];
      const Eigen::Vector3f& t = points_[index(u, v - kStep)];
      const Eigen::Vector3f& b = points_[index(u, v + kStep)];
      if (!continuous(p, l) || !continuous(p, r) || !continuous(p, t) || !continuous(p, b))
        continue;
      Eigen::Vector3f n = (r - l).cross(b - t);
      const float norm = n.norm();
      if (!(norm > 0.0f)) continue;
      n /= norm;
      if (n.dot(p) > 0.0f) n = -n;
      normals_[index(u, v)] = n;
    }
  }
}

std::vector<Eigen::Vector3d> OrganisedCloud::sample(int stride) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(valid_points_ / static_cast<std::size_t>(stride * stride) + 1);
  for (int v = 0; v < height_; v += stride) {
    for (int u = 0; u < width_; u += stride) {
      const Eigen::Vector3f& p = points_[index(u, v)];
      if (p.z() > 0.0f) out.push_back(p.cast<double>());
    }
  }
  return out;
}

GreyImage GreyImage::fromGrey(const cv::Mat& gray) {
  cv::Mat half, value;
  cv::resize(gray, half, cv::Size(gray.cols / 2, gray.rows / 2), 0, 0, cv::INTER_AREA);
  half.convertTo(value, CV_32F);
  return fromHalfResolution(value);
}

GreyImage GreyImage::fromHalfResolution(const cv::Mat& value) {
  GreyImage g;
  g.value_ = value;
  // Sobel's 3 x 3 kernel sums 8 times the gradient per pixel.
  cv::Sobel(g.value_, g.gx_, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(g.value_, g.gy_, CV_32F, 0, 1, 3, 1.0 / 8.0);
  return g;
}

void GreyImage::sample(double u, double v, double& value, Eigen::Vector2d& gradient) const {
  const int u0 = static_cast<int>(u), v0 = static_cast<int>(v);
  const float a = static_cast<float>(u - u0), b = static_cast<float>(v - v0);
  const float w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
  auto bilinear = [&](const cv::Mat& m) {
    const float* r0 = m.ptr<float>(v0);
    const float* r1 = m.ptr<float>(v0 + 1);
    return w00 * r0[u0] + w10 * r0[u0 + 1] + w01 * r1[u0] + w11 * r1[u0 + 1];
  };
  value = bilinear(value_);
  gradient = {bilinear(gx_), bilinear(gy_)};
}

std::vector<PhotometricPoint> selectPhotometricPoints(const GreyImage& image,
                                                      const OrganisedCloud& cloud,
                                                      double min_gradient, int per_cell) {
  constexpr int kCell = 8;
  std::vector<PhotometricPoint> out;
  std::vector<std::pair<float, int>> cell;
  for (int cy = 2; cy + kCell <= image.height() - 2; cy += kCell) {
    for (int cx = 2; cx + kCell <= image.width() - 2; cx += kCell) {
      cell.clear();
      for (int v = cy; v < cy + kCell; ++v) {
        for (int u = cx; u < cx + kCell; ++u) {
          const float g = image.gradientNormAt(u, v);
          if (g >= min_gradient && cloud.hasPoint(u, v))
            cell.emplace_back(-g, v * image.width() + u);
        }
      }
      const std::size_t n = std::min<std::size_t>(cell.size(), static_cast<std::size_t>(per_cell));
      std::partial_sort(cell.begin(), cell.begin() + static_cast<long>(n), cell.end());
      for (std::size_t i = 0; i < n; ++i) {
        const int u = cell[i].second % image.width(), v = cell[i].second / image.width();
        out.push_back({cloud.point(u, v).cast<double>(), image.valueAt(u, v)});
      }
    }
  }
  return out;
}

bool associate(const OrganisedCloud& ref, const Pose& T_ref_cam, const Eigen::Vector3d& p_cam,
               double max_distance, DenseMatch& match) {
  const Eigen::Vector3d q = T_ref_cam * p_cam;
  if (!(q.z() > 0.0)) return false;
  const Eigen::Vector2d uv = ref.camera().project(q);
  // floor(x + 0.5): the nearest cell, and much cheaper than lround in this hot loop.
  const int u = static_cast<int>(std::floor(uv.x() + 0.5)),
            v = static_cast<int>(std::floor(uv.y() + 0.5));
  if (u < 0 || v < 0 || u >= ref.width() || v >= ref.height() || !ref.hasNormal(u, v)) return false;
  const Eigen::Vector3d p = ref.point(u, v).cast<double>();
  if ((p - q).squaredNorm() > max_distance * max_distance) return false;
  match.q_ref = q;
  match.p_ref = p;
  match.n_ref = ref.normal(u, v).cast<double>();
  return true;
}

}  // namespace lintel::tracking
