#pragma once
// The global structural map: walls, grounds and doors accumulated over keyframes. Observed planes
// join map entities by normal angle, offset and overlap of spatial extent; each entity keeps a
// bounded support grid and constant-memory sums for its least-squares plane.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "lintel/core/plane.hpp"
#include "lintel/mapping/mapping_options.hpp"
#include "lintel/mapping/support_grid.hpp"
#include "lintel/mapping/wall_acceptance.hpp"
#include "lintel/perception/plane_segments.hpp"

namespace lintel::mapping {

/// A vertical planar entity (wall or door): its plane, a fixed in-plane axis u (horizontal,
/// up x n) and v = up . p, its support grid and plane sums.
struct VerticalEntity {
  int id = 0;
  Plane plane;  ///< horizontal normal, oriented towards the first camera that saw it
  Eigen::Vector3d axis_u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  SupportGrid grid;
  PlaneAccumulator sums;       ///< points seen on the side `plane.n` points to (the front face)
  PlaneAccumulator back_sums;  ///< points seen from the other side (the back face of a wall)
  std::vector<std::size_t> keyframes;

  double u(const Eigen::Vector3d& p) const { return axis_u.dot(p); }
  double v(const Eigen::Vector3d& p) const { return up.dot(p); }
  /// Where the entity has support: the columns and rows with at least `extent_fraction` of the
  /// peak count and `extent_min_sum` points. Doors use 10 % of the peak, which trims noise
  /// tails from their edges; walls, seen very unevenly along their length, use an absolute
  /// count so that rarely seen stretches still count.
  /// Empty when no column or row has that support (a wall glimpsed once).
  Extent2d extent() const { return grid.robustExtent(extent_fraction, extent_min_sum); }
  /// extent(), or where any point was seen when that is empty: what association and merging
  /// compare, so that a sparsely seen entity still meets the observations that overlap it.
  Extent2d seenExtent() const {
    const Extent2d e = extent();
    return e.empty ? grid.extent() : e;
  }
  double extent_fraction = 0.1;
  double extent_min_sum = 0;
  /// The world point on the plane whose grid coordinates are (u, v). The grid axis is fixed
  /// while the plane is refitted, so u is measured along axis_u, which may be slightly off
  /// the plane; the point is found on the plane itself.
  Eigen::Vector3d at(double u, double v) const;
  /// The centre of seenExtent().
  Eigen::Vector3d extentCentre() const;
  /// Adds points seen from the front (the side plane.n points to) or from the back.
  void addPoints(const perception::Points& points, bool back = false);
  /// The least-squares plane of each face seen; with both faces, the plane midway between them
  /// (a wall's centreline) and their distance as its thickness. Fitting both faces as one sheet
  /// would tilt the plane wherever the faces were seen over different stretches.
  void refit();
  double thickness = 0;  ///< distance between the two faces, 0 until both are seen
  void noteKeyframe(std::size_t kf);
  /// Follows a new estimate of up (more than half a degree from the entity's): the plane is
  /// refitted vertical under it and the support moves into the frame it gives. An entity made
  /// before the ground was seen (up from the camera alone) would otherwise stay tilted.
  void setUp(const Eigen::Vector3d& new_up);
  /// Each cell of `g` (this entity's grid or see-through grid) as the world point it stands
  /// for, with its count; addWorldCells puts such cells into a grid in this entity's frame.
  /// Moving cells between frames (a new up, a merge) goes through world points.
  using WorldCells = std::vector<std::pair<Eigen::Vector3d, std::uint32_t>>;
  WorldCells worldCells(const SupportGrid& g) const;
  void addWorldCells(SupportGrid& g, const WorldCells& cells) const;
  /// Where rays of unlabelled keyframes crossed the plane and went on to a surface beyond it,
  /// in the grid's coordinates: the plane is not there (a doorway, or above furniture's top).
  SupportGrid see_through;
};

struct MapWall : VerticalEntity {
  bool geometric =
      false;  ///< some observation of it was named a wall by orientation, not by labels
};

struct MapGround {
  int id = 0;
  Plane plane;       ///< normal = up
  SupportGrid grid;  ///< over two horizontal axes
  PlaneAccumulator sums;
  std::vector<std::size_t> keyframes;
  double height() const { return -plane.d; }
  /// The world point of grid coordinates (u, v) on the ground.
  Eigen::Vector3d at(double u, double v) const;
};

/// The two horizontal axes of a ground's support grid under `up` (a, b with a x b = up).
std::pair<Eigen::Vector3d, Eigen::Vector3d> groundAxes(const Eigen::Vector3d& up);

struct MapDoor : VerticalEntity {
  int wall = -1;  ///< host wall id, -1 when none
  /// Closed / open votes per candidate host wall: when the host is revised, the state is read
  /// from the votes cast against the final host only.
  std::map<int, std::pair<int, int>> votes;
  int closedVotes() const;
  int openVotes() const;
  bool closed() const { return closedVotes() > openVotes(); }
  /// DoorEvidence bits: labels when a labelled view saw it; a cue when it was seen in at least
  /// door_min_keyframes of the cue observations and a tenth of them (one noisy view does not make
  /// a handle).
  unsigned evidence = 0;
  std::array<int, 8> cue_views{};  ///< per evidence bit, the cue observations that showed it
  int cue_observations = 0;
  /// Found by the geometric path's cues alone (no labelled view).
  bool byCues() const;
};

/// What one keyframe added, for the report.
struct IntegrationStats {
  int walls_new = 0, walls_updated = 0, grounds = 0, doors = 0, merged = 0, rejected = 0;
};

class StructuralMap {
 public:
  explicit StructuralMap(const MappingOptions& options) : options_(options) { options_.validate(); }

  /// Adds the planes of keyframe `kf` seen from `camera` (world position) under world `up`.
  /// `labelled`: the segments' classes come from label images. Walls named by geometry alone
  /// also record where rays went past them (VerticalEntity::see_through); labelled walls are
  /// trusted and record nothing.
  IntegrationStats integrate(const std::vector<perception::PlaneSegment>& segments, std::size_t kf,
                             const Eigen::Vector3d& camera, const Eigen::Vector3d& up,
                             bool labelled = true);

  /// Adds one door observation of keyframe `kf` that the geometric path's cues found
  /// (door_cues.hpp), with the DoorEvidence bits that found it.
  void integrateDoorObservation(const perception::PlaneSegment& leaf, unsigned evidence,
                                std::size_t kf, const Eigen::Vector3d& camera);

  const std::vector<MapWall>& walls() const { return walls_; }
  const std::vector<MapGround>& grounds() const { return grounds_; }
  const std::vector<MapDoor>& doors() const { return doors_; }
  /// Doors seen often enough and large enough to report, on a reported host wall.
  std::vector<const MapDoor*> reportedDoors() const;
  /// Walls seen in enough keyframes, with an extent (some column and row of enough support),
  /// that behave like walls (wall_acceptance.hpp): on the building's dominant directions unless
  /// strongly supported, not the front of furniture. Decided at the end of each integrate().
  std::vector<const MapWall*> reportedWalls() const;
  bool wallReported(int id) const;
  /// Grounds that are not the top of furniture above a better-supported floor.
  std::vector<const MapGround*> reportedGrounds() const;
  /// Reported grounds with at least a tenth of the largest ground's support: floors a storey or
  /// a wall can stand on, not a stray floor-like patch.
  std::vector<const MapGround*> floorGrounds() const;
  /// The height of the floor something whose lowest seen point is at height `v` stands on: the
  /// highest floor ground at most 0.3 m above `v` (its lowest stretch may not have been seen);
  /// `v` itself when there is none.
  double floorBelow(double v) const;
  /// True when the door's plane agrees with its host wall's (the paper's equation 1), offsets
  /// compared at the door's centre `at`.
  bool doorCoplanarWithWall(const Plane& door, const Eigen::Vector3d& at,
                            const MapWall& wall) const;
  /// How far an observed plane (at `at`) lies from the face of `wall` it would be: the face it
  /// looks the same way as, or the wall's other face (behind it by up to wall_max_thickness).
  double faceDistance(const MapWall& wall, const Plane& observed, const Eigen::Vector3d& at) const;
  const MapWall* findWall(int id) const;
  /// Every wall merge so far, in order: (merged wall id, id of the wall it went into). Layers
  /// that key state by wall id replay it.
  const std::vector<std::pair<int, int>>& wallMerges() const { return wall_merges_; }

 private:
  bool integrateWall(const perception::PlaneSegment& s, std::size_t kf,
                     const Eigen::Vector3d& camera, const Eigen::Vector3d& up, bool labelled);
  void integrateGround(const perception::PlaneSegment& s, std::size_t kf,
                       const Eigen::Vector3d& up);
  MapDoor& integrateDoor(const perception::PlaneSegment& s, std::size_t kf,
                         const Eigen::Vector3d& camera, const Eigen::Vector3d& up);
  bool cueDoorShaped(const MapDoor& d) const;
  bool openingBesideHinge(const MapDoor& d) const;
  int hostWallOf(const VerticalEntity& door_observation) const;
  int mergeWalls();
  void recordRaysPastWalls(const std::vector<perception::PlaneSegment>& segments,
                           const Eigen::Vector3d& camera);
  void decideReported();
  WallCandidate wallCandidate(const MapWall& wall,
                              const std::vector<const MapGround*>& floors) const;

  MappingOptions options_;
  std::vector<MapWall> walls_;
  std::vector<MapGround> grounds_;
  std::vector<MapDoor> doors_;
  std::vector<std::pair<int, int>> wall_merges_;
  Eigen::Vector3d up_ = Eigen::Vector3d::UnitZ();               ///< the up of the last integrate()
  std::vector<std::size_t> reported_walls_, reported_grounds_;  ///< indices, by decideReported()
  /// Each wall's last WallCandidate with what it was computed from: decideReported runs every
  /// keyframe over every wall, and a candidate costs a pass over the wall's cells, so only the
  /// walls whose support, plane, up or floor changed are computed again (the cost of a keyframe
  /// grows with the walls it sees, not with the map).
  struct CandidateInputs {
    std::uint64_t grid = 0, see_through = 0;
    Eigen::Vector4d plane = Eigen::Vector4d::Zero();
    Eigen::Vector3d axis_u = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::Zero(),
                    map_up = Eigen::Vector3d::Zero();
    double extent_fraction = 0, extent_min_sum = 0, floor = 0;
    bool geometric = false;
    bool operator==(const CandidateInputs& o) const;
  };
  mutable std::unordered_map<int, std::pair<CandidateInputs, WallCandidate>> candidates_;
  int next_wall_id_ = 0, next_ground_id_ = 0, next_door_id_ = 0;
};

}  // namespace lintel::mapping
