#pragma once
// Strategy I: traversal evidence. For each wall, the camera centre's signed distance
// s_t = n . c_t + d over ordered keyframes; a sign change between consecutive keyframes, both
// within d_max of the plane, is a candidate crossing at the interpolated point. A candidate is
// believed once the camera has stayed on the far side for a sliding window of keyframes: a
// single noisy pose that jumps across the wall and back makes no crossing.
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/plane.hpp"
#include "lintel/passages/passage_options.hpp"

namespace lintel::passages {

struct Crossing {
  int wall = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< where the camera path meets the wall plane
  std::size_t keyframe = 0;                         ///< the first keyframe on the far side
};

class TraversalTracker {
 public:
  explicit TraversalTracker(const PassageOptions& options) : options_(options) {
    options_.validate();
  }

  /// The camera at `camera` in keyframe `kf`, against wall `wall` with plane `plane`. Call for
  /// every wall, keyframes in order.
  void observe(int wall, const Plane& plane, const Eigen::Vector3d& camera, std::size_t kf);
  /// Wall `from` was merged into wall `into`: its crossings move, its pending state is dropped.
  void mergeWall(int from, int into);
  /// Confirmed crossings, in the order they were confirmed.
  const std::vector<Crossing>& crossings() const { return crossings_; }

 private:
  struct Pending {
    Crossing crossing;
    double side = 0;
    int confirmations = 0;
  };
  struct WallTrack {
    double s = 0;
    Eigen::Vector3d camera = Eigen::Vector3d::Zero();
    bool has_last = false;
    std::optional<Pending> pending;
  };
  PassageOptions options_;
  std::map<int, WallTrack> tracks_;
  std::vector<Crossing> crossings_;
};

}  // namespace lintel::passages
