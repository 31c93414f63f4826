#include "lintel/tracking/map.hpp"

#include <algorithm>

namespace lintel::tracking {

int TrackerMap::addPoint(const Eigen::Vector3d& p_world, const Descriptor& d, int keyframe,
                         int feature) {
  MapPoint p;
  p.p_world = p_world;
  p.descriptor = d;
  p.first_keyframe = keyframe;
  const int id = static_cast<int>(points.size());
  points.push_back(std::move(p));
  addObservation(id, keyframe, feature);
  return id;
}

void TrackerMap::addObservation(int point, int keyframe, int feature) {
  points[point].observations.emplace_back(keyframe, feature);
  keyframes[keyframe].point_of_feature[feature] = point;
}

void TrackerMap::removeObservation(int point, int keyframe, int feature) {
  auto& obs = points[point].observations;
  obs.erase(std::remove(obs.begin(), obs.end(), std::make_pair(keyframe, feature)), obs.end());
  if (keyframes[keyframe].point_of_feature[feature] == point) {
    keyframes[keyframe].point_of_feature[feature] = -1;
  }
  if (obs.empty()) points[point].alive = false;
}

std::vector<int> TrackerMap::localPoints(int newest, int count) const {
  std::vector<int> out;
  int n = 0;
  for (int k = newest; k >= 0 && n < count; k = keyframes[k].parent, ++n) {
    for (int p : keyframes[k].point_of_feature) {
      if (p >= 0 && points[p].alive) out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void TrackerMap::cullPoints(int newest, int age) {
  const int k = newest - age;
  if (k < 0) return;
  for (int p : keyframes[k].point_of_feature) {
    if (p < 0 || !points[p].alive || points[p].first_keyframe != k) continue;
    if (points[p].observations.size() >= 2) continue;
    for (const auto& [kf, feature] : points[p].observations)
      keyframes[kf].point_of_feature[feature] = -1;
    points[p].observations.clear();
    points[p].observations.shrink_to_fit();
    points[p].alive = false;
  }
}

}  // namespace lintel::tracking
