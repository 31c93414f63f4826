#pragma once
// Passages, keyframe by keyframe, on top of the structural map: traversal evidence (strategy I),
// ray evidence and opening validation on each wall (strategy II), and doors, fused into one
// passage per physical opening; windows as a by-product of strategy II (docs/passages.md).
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/camera.hpp"
#include "lintel/core/frame.hpp"
#include "lintel/core/scene_graph.hpp"
#include "lintel/mapping/structural_map.hpp"
#include "lintel/passages/door_extent.hpp"
#include "lintel/passages/openings.hpp"
#include "lintel/passages/passage_options.hpp"
#include "lintel/passages/traversal.hpp"
#include "lintel/passages/wall_evidence.hpp"

namespace lintel::passages {

/// Milliseconds spent on one keyframe's passage update, by step.
struct PassageTiming {
  double traversal = 0, rays = 0, openings = 0, total = 0;
};

/// Which strategies may contribute (all by default; the ablation bench turns them off).
struct PassageStrategies {
  bool traversals = true, openings = true, doors = true;
};

struct Passage {
  int wall = -1;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< world
  double width = 0, height = 0;
  PassageKind kind = PassageKind::kUnknown;
  bool traversable = true;
  int door = -1;         ///< map door id, -1 when none
  int traversals = 0;    ///< confirmed camera crossings (strategy I)
  bool opening = false;  ///< validated as a geometric opening (strategy II)
  double confidence = 0;
};

struct Window {
  int wall = -1;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double width = 0, height = 0;
};

/// Counts for the report.
struct PassageStats {
  int crossings = 0, openings = 0, deferred = 0, rejected = 0, windows = 0;
};

class PassageDetector {
 public:
  PassageDetector(const CameraIntrinsics& camera, const PassageOptions& options,
                  PassageStrategies strategies = {});

  /// Updates the evidence with keyframe `kf` (its depth image at `T_world_cam`), after the
  /// structural map has integrated it.
  PassageTiming addKeyframe(std::size_t kf, const Frame& frame, const Pose& T_world_cam,
                            const mapping::StructuralMap& map);

  /// One passage per physical opening on the map's reported walls, from the evidence of the
  /// detector's strategies, or of `strategies` (an ablation: evidence is gathered the same).
  std::vector<Passage> passages(const mapping::StructuralMap& map) const {
    return passages(map, strategies_);
  }
  std::vector<Passage> passages(const mapping::StructuralMap& map,
                                const PassageStrategies& strategies) const;
  std::vector<Window> windows(const mapping::StructuralMap& map) const;
  /// The extent of every reported door on a wall with evidence, from its leaf, its wall and the
  /// openings in it (measureDoor); openings count only when `strategies` allows them.
  std::vector<DoorExtent> doorExtents(const mapping::StructuralMap& map) const {
    return doorExtents(map, strategies_);
  }
  std::vector<DoorExtent> doorExtents(const mapping::StructuralMap& map,
                                      const PassageStrategies& strategies) const;
  PassageStats stats() const;
  const std::map<int, WallEvidence>& evidence() const { return evidence_; }
  const PassageStrategies& strategies() const { return strategies_; }

 private:
  void update(std::size_t kf, const Frame& frame, const Pose& T_world_cam,
              const mapping::StructuralMap& map, PassageTiming& timing);
  void replayMerges(const mapping::StructuralMap& map);
  mapping::Extent2d evidenceExtent(const mapping::MapWall& wall) const;
  double groundHeight(const mapping::StructuralMap& map, const mapping::MapWall& wall) const;
  bool ownsGapCrossing(const mapping::StructuralMap& map, const mapping::MapWall& wall,
                       const Eigen::Vector3d& point) const;
  /// The wall's confirmed crossings as evidence-grid (u, v), kept when inside its extent (or a
  /// gap it owns) and at a plausible height above `ground`.
  std::vector<Eigen::Vector2d> crossingsOf(const mapping::StructuralMap& map,
                                           const mapping::MapWall& wall, double ground) const;

  CameraIntrinsics camera_;
  PassageOptions options_;
  PassageStrategies strategies_;
  TraversalTracker traversals_;
  std::map<int, WallEvidence> evidence_;
  std::map<int, std::vector<Opening>> openings_;
  /// What each wall's openings were last judged from: findOpenings is a function of these, so
  /// a wall whose evidence, extent and ground are unchanged keeps its openings unjudged.
  struct JudgedFrom {
    std::uint64_t evidence_version = 0;
    mapping::Extent2d extent;
    double ground = 0;
    bool operator==(const JudgedFrom& o) const {
      return evidence_version == o.evidence_version && extent.empty == o.extent.empty &&
             extent.u_min == o.extent.u_min && extent.u_max == o.extent.u_max &&
             extent.v_min == o.extent.v_min && extent.v_max == o.extent.v_max &&
             ground == o.ground;
    }
  };
  std::map<int, JudgedFrom> judged_from_;
  std::size_t merges_seen_ = 0;
};

}  // namespace lintel::passages
