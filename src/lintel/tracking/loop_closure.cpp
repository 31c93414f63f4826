#include "lintel/tracking/loop_closure.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "lintel/core/angles.hpp"

namespace lintel::tracking {

std::vector<int> loopCandidates(const TrackerMap& map, int newest, const TrackingOptions& options) {
  const TrackerKeyframe& now = map.keyframes[newest];
  const Eigen::Vector3d axis = now.T_world_cam.linear().col(2);
  const double cos_max = std::cos(degToRad(options.loop_search_angle_deg));
  // Keyframes that share a map point with the new one still track the same view: no loop.
  std::vector<char> covisible(map.keyframes.size(), 0);
  for (int p : now.point_of_feature) {
    if (p < 0) continue;
    for (const auto& [kf, feature] : map.points[p].observations) covisible[kf] = 1;
  }
  std::vector<std::pair<double, int>> near;  // (distance, id)
  for (int id = 0; id + options.loop_min_keyframe_gap <= newest; ++id) {
    const TrackerKeyframe& old = map.keyframes[id];
    if (old.segment != now.segment || covisible[id]) continue;
    const double distance = (old.T_world_cam.translation() - now.T_world_cam.translation()).norm();
    if (distance > options.loop_search_radius) continue;
    if (old.T_world_cam.linear().col(2).dot(axis) < cos_max) continue;
    near.emplace_back(distance, id);
  }
  // Ties go to the older keyframe (pairs compare the id second): deterministic.
  std::sort(near.begin(), near.end());
  std::vector<int> out;
  for (const auto& [distance, id] : near) {
    if (static_cast<int>(out.size()) == options.loop_candidates) break;
    out.push_back(id);
  }
  return out;
}

Matrix6d loopInformation(const CameraIntrinsics& camera, const Pose& T_world_cam,
                         const std::vector<FeatureObservation>& inliers,
                         const TrackingOptions& options) {
  Matrix6d information = Matrix6d::Zero();
  const Pose T_cam_world = T_world_cam.inverse();
  for (const FeatureObservation& f : inliers) {
    Eigen::Vector2d r;
    Eigen::Matrix<double, 2, 6> J;
    if (!reprojectionResidual(camera, T_world_cam, f.p_world, f.uv, r, &J)) continue;
    const double z = (T_cam_world * f.p_world).z();
    const double point_px = camera.fx * depthSigma(z, options) / z;
    information += J.transpose() * J / (f.sigma_px * f.sigma_px + point_px * point_px);
  }
  return information;
}

SegmentPoseGraph segmentPoseGraph(const TrackerMap& map, int newest,
                                  const std::vector<LoopEdge>& loops,
                                  const TrackingOptions& options) {
  SegmentPoseGraph out;
  const int segment = map.keyframes[newest].segment;
  std::vector<int> slot_of(static_cast<std::size_t>(newest) + 1, -1);
  for (int id = 0; id <= newest; ++id) {
    const TrackerKeyframe& kf = map.keyframes[id];
    if (kf.segment != segment) continue;
    slot_of[id] = static_cast<int>(out.keyframe_ids.size());
    out.keyframe_ids.push_back(id);
    out.graph.poses.push_back(kf.T_world_cam);
    out.graph.fixed.push_back(out.keyframe_ids.size() == 1);
  }
  const Matrix6d chain = relativePoseInformation(
      options.loop_chain_translation_sigma, degToRad(options.loop_chain_rotation_sigma_deg));
  for (int id : out.keyframe_ids) {
    const TrackerKeyframe& kf = map.keyframes[id];
    if (kf.parent < 0 || slot_of[kf.parent] < 0) continue;
    const Pose T_parent_kf = map.keyframes[kf.parent].T_world_cam.inverse() * kf.T_world_cam;
    out.graph.edges.push_back({slot_of[kf.parent], slot_of[id], T_parent_kf, chain, false});
  }
  for (const LoopEdge& e : loops) {
    if (e.new_keyframe > newest || slot_of[e.old_keyframe] < 0 || slot_of[e.new_keyframe] < 0)
      continue;
    out.graph.edges.push_back(
        {slot_of[e.old_keyframe], slot_of[e.new_keyframe], e.T_old_new, e.information, true});
    ++out.loops;
  }
  return out;
}

std::vector<Pose> loopCorrections(const TrackerMap& map, const SegmentPoseGraph& solved_graph,
                                  const PoseGraphResult& result) {
  std::vector<Pose> corrections(map.keyframes.size(), Pose::Identity());
  if (!result.solved || solved_graph.keyframe_ids.empty()) return corrections;
  for (std::size_t s = 0; s < solved_graph.keyframe_ids.size(); ++s) {
    corrections[solved_graph.keyframe_ids[s]] =
        result.poses[s] * solved_graph.graph.poses[s].inverse();
  }
  // Keyframes added since move with their parent (parents are older: one forward pass), which
  // is the graph's newest for a walk that went on, and an old keyframe after a relocalisation.
  const int newest = solved_graph.keyframe_ids.back();
  const int segment = map.keyframes[newest].segment;
  for (std::size_t id = static_cast<std::size_t>(newest) + 1; id < map.keyframes.size(); ++id) {
    const TrackerKeyframe& kf = map.keyframes[id];
    if (kf.segment == segment && kf.parent >= 0) corrections[id] = corrections[kf.parent];
  }
  return corrections;
}

void applyCorrections(TrackerMap& map, const std::vector<Pose>& corrections) {
  for (TrackerKeyframe& kf : map.keyframes) {
    kf.T_world_cam = orthonormalised(corrections[kf.id] * kf.T_world_cam);
  }
  for (MapPoint& p : map.points) {
    if (p.first_keyframe >= 0) p.p_world = corrections[p.first_keyframe] * p.p_world;
  }
}

}  // namespace lintel::tracking
