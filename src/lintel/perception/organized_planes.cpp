#include "lintel/perception/organized_planes.hpp"

#include "lintel/core/angles.hpp"
#include "lintel/core/plane_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

namespace lintel::perception {

namespace {

// A cell's or region's plane from its sums, its normal turned towards the camera at the origin.
void fitTowardsCamera(const PlaneAccumulator& m, Eigen::Vector3d& n, double& d, double& rms) {
  const PlaneAccumulator::Fit f = m.fit();
  n = f.n.dot(m.mean()) > 0 ? Eigen::Vector3d(-f.n) : f.n;
  d = -n.dot(m.mean());
  rms = f.rms;
}

struct Cell {
  PlaneAccumulator moments;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  double d = 0, rms = 0, range = 0;
  bool planar = false;
  int region = -1;
  std::vector<Eigen::Vector3f> samples;
};

}  // namespace

std::vector<PlaneSegment> extractOrganizedPlanes(const cv::Mat& depth, const CameraIntrinsics& cam,
                                                 const Pose& T_world_cam,
                                                 const OrganizedPlaneOptions& o) {
  const int cols = depth.cols / o.cell_px, rows = depth.rows / o.cell_px;
  std::vector<Cell> cells(static_cast<std::size_t>(cols * rows));
  const int per_cell = (o.cell_px / o.sample_stride) * (o.cell_px / o.sample_stride);
  // 1. Per-cell sums in the camera frame.
  for (int cy = 0; cy < rows; ++cy) {
    for (int cx = 0; cx < cols; ++cx) {
      Cell& c = cells[static_cast<std::size_t>(cy * cols + cx)];
      for (int v = cy * o.cell_px; v < (cy + 1) * o.cell_px; v += o.sample_stride) {
        const float* row = depth.ptr<float>(v);
        for (int u = cx * o.cell_px; u < (cx + 1) * o.cell_px; u += o.sample_stride) {
          const double z = row[u];
          if (!(z >= o.min_range && z <= o.max_range)) continue;
          const Eigen::Vector3d p = cam.backProject(u, v, z);
          c.moments.add(p);
          c.samples.push_back(p.cast<float>());
        }
      }
      if (c.moments.count < o.min_valid_fraction * per_cell) continue;
      fitTowardsCamera(c.moments, c.n, c.d, c.rms);
      c.range = c.moments.mean().norm();
      c.planar = c.rms < o.max_cell_rms * std::max(1.0, c.range * c.range);
    }
  }
  // 2. Region growing from the flattest cells, over 4-neighbours with a similar plane.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].planar) order.push_back(i);
  }
  std::sort(order.begin(), order.end(),
            [&](auto a, auto b) { return cells[a].rms < cells[b].rms; });
  const double cos_angle = std::cos(degToRad(o.max_angle_deg));
  struct Region {
    PlaneAccumulator moments;
    std::vector<std::size_t> cells;
    Eigen::Vector3d n;
    double d;
  };
  std::vector<Region> regions;
  for (std::size_t seed : order) {
    if (cells[seed].region >= 0) continue;
    Region r{cells[seed].moments, {seed}, cells[seed].n, cells[seed].d};
    const int id = static_cast<int>(regions.size());
    cells[seed].region = id;
    std::queue<std::size_t> frontier;
    frontier.push(seed);
    while (!frontier.empty()) {
      const std::size_t i = frontier.front();
      frontier.pop();
      const int cx = static_cast<int>(i) % cols, cy = static_cast<int>(i) / cols;
      for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nx = cx + dx, ny = cy + dy;
        if (nx < 0 || ny < 0 || nx >= cols || ny >= rows) continue;
        const std::size_t j = static_cast<std::size_t>(ny * cols + nx);
        Cell& c = cells[j];
        if (!c.planar || c.region >= 0) continue;
        const double offset_tol = o.max_offset * std::max(1.0, c.range * c.range);
        if (std::abs(c.n.dot(r.n)) < cos_angle ||
            std::abs(r.n.dot(c.moments.mean()) + r.d) > offset_tol)
          continue;
        c.region = id;
        r.cells.push_back(j);
        r.moments.merge(c.moments);
        double rms;
        fitTowardsCamera(r.moments, r.n, r.d, rms);
        frontier.push(j);
      }
    }
    regions.push_back(std::move(r));
  }
  // 3. Merge coplanar regions (split by an occluder, or grown from two seeds), largest first.
  std::sort(regions.begin(), regions.end(),
            [](const Region& a, const Region& b) { return a.cells.size() > b.cells.size(); });
  std::vector<bool> absorbed(regions.size(), false);
  for (std::size_t a = 0; a < regions.size(); ++a) {
    if (absorbed[a] || static_cast<int>(regions[a].cells.size()) < 2) continue;
    for (std::size_t b = a + 1; b < regions.size(); ++b) {
      if (absorbed[b]) continue;
      const Eigen::Vector3d mb = regions[b].moments.mean();
      const double tol = o.max_offset * std::max(1.0, mb.squaredNorm());
      if (std::abs(regions[a].n.dot(regions[b].n)) < cos_angle ||
          std::abs(regions[a].n.dot(mb) + regions[a].d) > tol)
        continue;
      regions[a].moments.merge(regions[b].moments);
      regions[a].cells.insert(regions[a].cells.end(), regions[b].cells.begin(),
                              regions[b].cells.end());
      double rms;
      fitTowardsCamera(regions[a].moments, regions[a].n, regions[a].d, rms);
      absorbed[b] = true;
    }
  }
  // 4. Planes in the world frame, with their cells' samples as support.
  std::vector<PlaneSegment> out;
  const Eigen::Matrix3f R = T_world_cam.linear().cast<float>();
  const Eigen::Vector3f t = T_world_cam.translation().cast<float>();
  for (std::size_t a = 0; a < regions.size(); ++a) {
    const Region& r = regions[a];
    if (absorbed[a] || static_cast<int>(r.cells.size()) < o.min_region_cells) continue;
    PlaneSegment s;
    s.cls = SemanticClass::kOther;
    s.plane = Plane{r.n, r.d}.transformed(T_world_cam);
    for (std::size_t i : r.cells) {
      for (const auto& p : cells[i].samples) s.points.push_back(R * p + t);
    }
    s.centroid = T_world_cam * r.moments.mean();
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace lintel::perception
