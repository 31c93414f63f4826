#include "lintel/passages/traversal.hpp"

#include <cmath>

namespace lintel::passages {

void TraversalTracker::observe(int wall, const Plane& plane, const Eigen::Vector3d& camera,
                               std::size_t kf) {
  WallTrack& track = tracks_[wall];
  const double s = plane.signedDistance(camera);
  if (track.has_last && s != 0.0) {
    const double d_max = options_.traversal_max_distance;
    const bool crossed = track.s * s < 0 && std::abs(track.s) < d_max && std::abs(s) < d_max;
    const double side = s > 0 ? 1.0 : -1.0;
    if (crossed) {
      if (track.pending && track.pending->side != side) {
        // Back across before the first crossing was believed: both were noise (or a step in
        // and out of a doorway); neither counts.
        track.pending.reset();
      } else {
        const double f = track.s / (track.s - s);
        track.pending = Pending{{wall, track.camera + f * (camera - track.camera), kf}, side, 1};
      }
    } else if (track.pending) {
      if (track.pending->side == side) {
        ++track.pending->confirmations;
      } else {
        track.pending.reset();  // back on the near side without a crossing near the wall
      }
    }
    if (track.pending && track.pending->confirmations >= options_.traversal_confirm_keyframes) {
      crossings_.push_back(track.pending->crossing);
      track.pending.reset();
    }
  }
  if (s != 0.0) {
    track.s = s;
    track.camera = camera;
    track.has_last = true;
  }
}

void TraversalTracker::mergeWall(int from, int into) {
  tracks_.erase(from);
  for (auto& c : crossings_) {
    if (c.wall == from) c.wall = into;
  }
}

}  // namespace lintel::passages
