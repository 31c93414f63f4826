#include "lintel/mapping/door_cues.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>

#include "lintel/core/vocabulary.hpp"

namespace lintel::mapping {

namespace {

// A reported wall as this keyframe sees it: the side the camera is on, where that side's face
// lies (m from the centreline, towards the camera) and the window of its grid a door could
// occupy, from the floor to above a leaf's height.
struct WallView {
  const MapWall* wall = nullptr;
  double side = 1;  ///< +1: the camera is on the side the normal points to
  double face = 0;  ///< the face's offset from the plane, towards the camera
  double floor = 0;
  double u0 = 0, v0 = 0;
  int nu = 0, nv = 0;
};

// Sums over the pixels that fell in one cell of a wall's grid in this keyframe.
struct CellSums {
  int n = 0;
  double offset = 0;  ///< towards the camera from the plane, summed
  double range = 0;   ///< from the camera, summed
  double nearest = -std::numeric_limits<double>::infinity();  ///< the largest offset
  Eigen::Vector3d colour{0, 0, 0};                            ///< B, G, R summed
};

// What a cell shows, relative to its wall's face.
struct CellLook {
  bool seen = false, recessed = false, proud = false, flush = false, coloured = false;
  double offset = 0;   ///< mean, towards the camera from the plane
  double nearest = 0;  ///< the sample nearest the camera: a handle's, in a cell it crosses
  double range = 0;    ///< mean, from the camera
};

// The region of one keyframe's wall grid that a cue marked, before validation.
struct LeafRegion {
  double u_min = 0, u_max = 0, v_min = 0, v_max = 0;
  int cells = 0;
  int known = 0;  ///< cells of its box that are in it or were seen (the rest are unknown)
  double recessed_share = 0;  ///< of its cells recessed
  double coloured_share = 0;  ///< of its cells of another colour than the wall
  bool casing = false;        ///< the cells beside and above it stand proud of the face around them
  bool handle = false;        ///< something stands out of it at a handle's height near a side
  std::vector<Eigen::Vector3d> points;  ///< world points: one per cell, at its mean depth
};

constexpr int kMinCellSamples = 3;
constexpr int kMinFacePoints = 30;
// A casing stands 1-2 cm proud of the face: more than noise, less than a picture frame.
constexpr double kProudMin = 0.008, kProudMax = 0.04;
// Samples up to this far in front of the face are binned: a lever handle stands 5-8 cm out of
// its leaf, and its leaf may be flush with the face.
constexpr double kBinFront = 0.09;

double faceOffsetFromSums(const MapWall& w, double side) {
  const PlaneAccumulator& face = side > 0 ? w.sums : w.back_sums;
  if (face.count < kMinFacePoints) return 0.0;
  return side * w.plane.signedDistance(face.mean());
}

std::vector<WallView> wallsInView(const StructuralMap& map, const Eigen::Vector3d& camera,
                                  const MappingOptions& o) {
  std::vector<WallView> views;
  const double cell = o.support_cell;
  for (const MapWall* w : map.reportedWalls()) {
    const Extent2d e = w->extent();
    if (e.empty) continue;
    WallView view;
    view.wall = w;
    const double distance = w->plane.signedDistance(camera);
    if (std::abs(distance) > o.door_cue_max_range) continue;
    view.side = distance >= 0 ? 1.0 : -1.0;
    view.face = faceOffsetFromSums(*w, view.side);
    view.floor = map.floorBelow(e.v_min);
    view.u0 = e.u_min - 2 * cell;
    view.v0 = view.floor - 2 * cell;
    view.nu = static_cast<int>(std::ceil((e.u_max - e.u_min) / cell)) + 4;
    view.nv = static_cast<int>(std::ceil((o.door_leaf_max_height + 0.3) / cell)) + 2;
    views.push_back(view);
  }
  return views;
}

// Bins every stride-th pixel near a wall's face into that wall's grid.
std::vector<std::vector<CellSums>> binPixels(const Frame& frame, const CameraIntrinsics& camera,
                                             const Pose& T_world_cam,
                                             const std::vector<WallView>& views,
                                             const MappingOptions& o) {
  std::vector<std::vector<CellSums>> grids(views.size());
  for (std::size_t i = 0; i < views.size(); ++i)
    grids[i].resize(static_cast<std::size_t>(views[i].nu * views[i].nv));
  if (views.empty()) return grids;
  const bool colour = !frame.rgb.empty() && frame.rgb.size() == frame.depth.size();
  const double cell = o.support_cell;
  const int s = o.door_cue_stride > 0
                    ? o.door_cue_stride
                    : std::max(1, static_cast<int>(std::floor(camera.fx * 0.0125 / 2.0 + 0.5)));
  for (int y = s / 2; y < frame.depth.rows; y += s) {
    const float* depth = frame.depth.ptr<float>(y);
    const cv::Vec3b* rgb = colour ? frame.rgb.ptr<cv::Vec3b>(y) : nullptr;
    for (int x = s / 2; x < frame.depth.cols; x += s) {
      const double z = depth[x];
      if (!(z > 0) || z > o.door_cue_max_range) continue;
      const Eigen::Vector3d p = T_world_cam * camera.backProject(x, y, z);
      for (std::size_t i = 0; i < views.size(); ++i) {
        const WallView& view = views[i];
        const double offset = view.side * view.wall->plane.signedDistance(p);
        const double from_face = offset - view.face;
        if (from_face < -(o.door_cue_max_recess + 0.05) || from_face > kBinFront) continue;
        const int iu = static_cast<int>(std::floor((view.wall->u(p) - view.u0) / cell));
        const int iv = static_cast<int>(std::floor((view.wall->v(p) - view.v0) / cell));
        if (iu < 0 || iv < 0 || iu >= view.nu || iv >= view.nv) continue;
        CellSums& c = grids[i][static_cast<std::size_t>(iv * view.nu + iu)];
        ++c.n;
        c.offset += offset;
        c.range += z;
        c.nearest = std::max(c.nearest, offset);
        if (rgb) c.colour += Eigen::Vector3d(rgb[x][0], rgb[x][1], rgb[x][2]);
      }
    }
  }
  return grids;
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// The face as the cells show it: the median offset of the cells near the face the map expects.
// Most of a wall is its face, and the median is not pulled by the leaf or the casing.
double measuredFace(const std::vector<CellSums>& cells, double expected) {
  std::vector<double> near;
  for (const CellSums& c : cells) {
    if (c.n < kMinCellSamples) continue;
    const double offset = c.offset / c.n;
    if (std::abs(offset - expected) < 0.03) near.push_back(offset);
  }
  return near.size() < 20 ? expected : median(std::move(near));
}

// Chromaticity (r, g of r + g + b = 1) and brightness: the headlight shading of a face scales
// its brightness across the view, and leaves its chromaticity.
struct Colour {
  Eigen::Vector2d chroma{1.0 / 3, 1.0 / 3};
  double brightness = 0;
};

Colour colourOf(const Eigen::Vector3d& bgr) {
  const double sum = bgr.sum();
  Colour c;
  c.brightness = sum / 3;
  if (sum > 1e-6) c.chroma = Eigen::Vector2d(bgr[2] / sum, bgr[1] / sum);
  return c;
}

std::vector<CellLook> lookOfCells(const std::vector<CellSums>& cells, double face, bool colour,
                                  const MappingOptions& o) {
  std::vector<CellLook> looks(cells.size());
  std::vector<double> chroma_r, chroma_g, brightness;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const CellSums& c = cells[i];
    if (c.n < kMinCellSamples) continue;
    CellLook& l = looks[i];
    l.seen = true;
    l.offset = c.offset / c.n;
    l.nearest = c.nearest;
    l.range = c.range / c.n;
    const double recess = face - l.offset;
    l.recessed = recess >= o.door_cue_min_recess && recess <= o.door_cue_max_recess;
    l.proud = -recess >= kProudMin && -recess <= kProudMax;
    l.flush = std::abs(recess) < o.door_cue_min_recess / 2;
    if (l.flush && colour) {
      const Colour k = colourOf(c.colour / c.n);
      chroma_r.push_back(k.chroma.x()), chroma_g.push_back(k.chroma.y());
      brightness.push_back(k.brightness);
    }
  }
  if (!colour || chroma_r.size() < 20) return looks;
  // The wall's own colour: the median of its flush cells.
  const Eigen::Vector2d wall_chroma(median(chroma_r), median(chroma_g));
  const double wall_brightness = std::max(1.0, median(brightness));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    CellLook& l = looks[i];
    if (!l.seen || l.proud || face - l.offset > o.door_cue_max_recess) continue;
    const Colour k = colourOf(cells[i].colour / cells[i].n);
    const double ratio = std::max(k.brightness, 1.0) / wall_brightness;
    l.coloured = (k.chroma - wall_chroma).norm() > o.door_cue_chroma ||
                 ratio > o.door_cue_brightness || ratio < 1 / o.door_cue_brightness;
  }
  return looks;
}

// The mask with one-cell gaps closed (a handle, a noisy cell), then split into 4-connected
// regions; each region is a list of cell indices.
std::vector<std::vector<int>> regionsOf(std::vector<char> mask, int nu, int nv) {
  const auto at = [&](int iu, int iv) {
    return iu >= 0 && iv >= 0 && iu < nu && iv < nv && mask[static_cast<std::size_t>(iv * nu + iu)];
  };
  std::vector<char> closed = mask;
  for (int iv = 0; iv < nv; ++iv) {
    for (int iu = 0; iu < nu; ++iu) {
      if ((at(iu - 1, iv) && at(iu + 1, iv)) || (at(iu, iv - 1) && at(iu, iv + 1)))
        closed[static_cast<std::size_t>(iv * nu + iu)] = 1;
    }
  }
  mask = std::move(closed);
  std::vector<std::vector<int>> regions;
  std::vector<char> done(mask.size(), 0);
  for (int start = 0; start < nu * nv; ++start) {
    if (!mask[static_cast<std::size_t>(start)] || done[static_cast<std::size_t>(start)]) continue;
    std::vector<int> region{start}, stack{start};
    done[static_cast<std::size_t>(start)] = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int iu = c % nu, iv = c / nu;
      const std::pair<int, int> next[] = {{iu - 1, iv}, {iu + 1, iv}, {iu, iv - 1}, {iu, iv + 1}};
      for (const auto& [nu_, nv_] : next) {
        if (!at(nu_, nv_)) continue;
        const int k = nv_ * nu + nu_;
        if (done[static_cast<std::size_t>(k)]) continue;
        done[static_cast<std::size_t>(k)] = 1;
        region.push_back(k);
        stack.push_back(k);
      }
    }
    regions.push_back(std::move(region));
  }
  return regions;
}

// Median offset of the seen cells in columns [iu0, iu1] and rows [iv0, iv1], or nullopt with
// fewer than `min_cells` of them.
std::optional<double> medianOffset(const std::vector<CellLook>& looks, const WallView& view,
                                   int iu0, int iu1, int iv0, int iv1, std::size_t min_cells) {
  std::vector<double> offsets;
  for (int iv = std::max(iv0, 0); iv <= std::min(iv1, view.nv - 1); ++iv) {
    for (int iu = std::max(iu0, 0); iu <= std::min(iu1, view.nu - 1); ++iu) {
      const CellLook& l = looks[static_cast<std::size_t>(iv * view.nu + iu)];
      if (l.seen) offsets.push_back(l.offset);
    }
  }
  if (offsets.size() < min_cells) return std::nullopt;
  return median(std::move(offsets));
}

// A casing: the two-cell bands beside the region (and above it) stand proud of the wall's face
// just beyond them. Medians, against the face nearby, so that noise and a slightly bent wall do
// not make one.
bool hasCasing(const std::vector<CellLook>& looks, const WallView& view, int iu0, int iu1, int iv0,
               int iv1) {
  constexpr std::size_t kMinCells = 8;
  int sides = 0;
  for (const int dir : {-1, +1}) {
    const int edge = dir < 0 ? iu0 : iu1;
    const auto band = medianOffset(looks, view, std::min(edge + dir, edge + 2 * dir),
                                   std::max(edge + dir, edge + 2 * dir), iv0, iv1, kMinCells);
    const auto face = medianOffset(looks, view, std::min(edge + 4 * dir, edge + 7 * dir),
                                   std::max(edge + 4 * dir, edge + 7 * dir), iv0, iv1, kMinCells);
    sides += band && face && *band - *face >= kProudMin && *band - *face <= kProudMax;
  }
  const auto head = medianOffset(looks, view, iu0, iu1, iv1 + 1, iv1 + 2, kMinCells);
  const auto above = medianOffset(looks, view, iu0, iu1, iv1 + 4, iv1 + 7, kMinCells);
  const bool head_proud =
      head && above && *head - *above >= kProudMin && *head - *above <= kProudMax;
  return sides + head_proud >= 2;
}

// A handle: at 0.8-1.25 m, within the four columns inside either side of the leaf, a sample
// stands 4.5 cm or more out of the leaf and pulls its cell's mean forward, while the leaf two
// rows above and below it is flat (a lever is a few cm tall; furniture in front of a wall, or a
// box on the floor, is taller). Judged only on cells within 3 m, where the sensor's noise is
// well below that.
bool hasHandle(const std::vector<CellLook>& looks, const WallView& view, double leaf, int iu0,
               int iu1, double cell) {
  constexpr double kOut = 0.045, kMeanOut = 0.008, kFlat = 0.02, kMaxRange = 3.0;
  const auto look = [&](int iu, int iv) -> const CellLook* {
    if (iu < 0 || iv < 0 || iu >= view.nu || iv >= view.nv) return nullptr;
    const CellLook& l = looks[static_cast<std::size_t>(iv * view.nu + iu)];
    return l.seen ? &l : nullptr;
  };
  const auto flat = [&](int iu, int iv) {
    const CellLook* l = look(iu, iv);
    return l && std::abs(l->offset - leaf) < kMeanOut && l->nearest - leaf < kFlat;
  };
  const int iv_lo = static_cast<int>(std::floor((view.floor + 0.8 - view.v0) / cell));
  const int iv_hi = static_cast<int>(std::floor((view.floor + 1.25 - view.v0) / cell));
  for (int iv = iv_lo; iv <= iv_hi; ++iv) {
    for (int k = 1; k <= 4; ++k) {
      for (const int iu : {iu0 + k, iu1 - k}) {
        if (iu <= iu0 || iu >= iu1) continue;
        const CellLook* l = look(iu, iv);
        if (l && l->range <= kMaxRange && l->nearest - leaf >= kOut &&
            l->offset - leaf >= kMeanOut && flat(iu, iv - 2) && flat(iu, iv + 2))
          return true;
      }
    }
  }
  return false;
}

LeafRegion describe(const std::vector<int>& cells, const std::vector<CellLook>& looks,
                    const WallView& view, double cell) {
  LeafRegion r;
  int iu0 = view.nu, iu1 = -1, iv0 = view.nv, iv1 = -1, recessed = 0, coloured = 0, measured = 0;
  std::vector<double> offsets;
  for (const int c : cells) {
    const int iu = c % view.nu, iv = c / view.nu;
    iu0 = std::min(iu0, iu), iu1 = std::max(iu1, iu), iv0 = std::min(iv0, iv),
    iv1 = std::max(iv1, iv);
    const CellLook& l = looks[static_cast<std::size_t>(c)];
    if (!l.seen) continue;  // a gap the closing filled
    ++measured;
    recessed += l.recessed;
    coloured += l.coloured;
    offsets.push_back(l.offset);
    const double u = view.u0 + (iu + 0.5) * cell, v = view.v0 + (iv + 0.5) * cell;
    r.points.push_back(view.wall->at(u, v) + view.side * l.offset * view.wall->plane.n);
  }
  r.cells = static_cast<int>(cells.size());
  r.u_min = view.u0 + iu0 * cell, r.u_max = view.u0 + (iu1 + 1) * cell;
  r.v_min = view.v0 + iv0 * cell, r.v_max = view.v0 + (iv1 + 1) * cell;
  if (measured > 0) {
    r.recessed_share = static_cast<double>(recessed) / measured;
    r.coloured_share = static_cast<double>(coloured) / measured;
  }
  // Cells of the box outside the region count against its fill only when seen: from afar a
  // leaf's grid is sampled sparsely and many of its cells hold too few samples to say anything.
  int seen_in_box = 0;
  for (int iv = iv0; iv <= iv1; ++iv) {
    for (int iu = iu0; iu <= iu1; ++iu)
      seen_in_box += looks[static_cast<std::size_t>(iv * view.nu + iu)].seen;
  }
  r.known = r.cells + seen_in_box - measured;
  r.casing = hasCasing(looks, view, iu0, iu1, iv0, iv1);
  if (!offsets.empty()) r.handle = hasHandle(looks, view, median(offsets), iu0, iu1, cell);
  return r;
}

// A region a leaf could be, seen in part or whole: at least a strip of a leaf, no larger than
// one, filling most of its box, standing on the floor.
bool leafShaped(const LeafRegion& r, double floor, double cell, const MappingOptions& o) {
  constexpr double kMinWidth = 0.25, kMinHeight = 0.5, kMinFill = 0.6;
  const double width = r.u_max - r.u_min, height = r.v_max - r.v_min;
  if (width < kMinWidth || width > o.door_leaf_max_width + 2 * cell) return false;
  if (height < kMinHeight || height > o.door_leaf_max_height + 2 * cell) return false;
  if (r.cells < kMinFill * r.known) return false;
  return r.v_min <= floor + o.door_leaf_floor_gap + cell;
}

bool overlaps(const LeafRegion& a, const LeafRegion& b) {
  return a.u_min < b.u_max && b.u_min < a.u_max && a.v_min < b.v_max && b.v_min < a.v_max;
}

unsigned evidenceOf(const LeafRegion& r) {
  constexpr double kShare = 0.5;
  unsigned e = 0;
  if (r.recessed_share >= kShare) e |= bit(DoorEvidence::kDepth);
  if (r.coloured_share >= kShare) e |= bit(DoorEvidence::kColour);
  if (r.casing) e |= bit(DoorEvidence::kCasing);
  if (r.handle) e |= bit(DoorEvidence::kHandle);
  return e;
}

DoorLeafObservation observationOf(const LeafRegion& r, const WallView& view, unsigned evidence) {
  DoorLeafObservation obs;
  obs.wall = view.wall->id;
  obs.evidence = evidence;
  perception::PlaneSegment& s = obs.segment;
  s.cls = SemanticClass::kDoor;
  for (const Eigen::Vector3d& p : r.points) {
    s.points.push_back(p.cast<float>());
    s.centroid += p;
  }
  s.centroid /= static_cast<double>(r.points.size());
  s.plane = Plane::fromPointNormal(s.centroid, view.side * view.wall->plane.n);
  return obs;
}

// The leaves of one wall in this keyframe, by the cues `mode` allows.
std::vector<DoorLeafObservation> leavesOf(const WallView& view, const std::vector<CellSums>& sums,
                                          bool colour, const MappingOptions& o) {
  const double cell = o.support_cell;
  const double face = measuredFace(sums, view.face);
  const std::vector<CellLook> looks = lookOfCells(sums, face, colour, o);
  const bool use_depth = o.door_cues != "colour", use_colour = o.door_cues != "depth";
  std::vector<char> recessed(looks.size()), coloured(looks.size());
  for (std::size_t i = 0; i < looks.size(); ++i)
    recessed[i] = looks[i].recessed, coloured[i] = looks[i].coloured;
  std::vector<DoorLeafObservation> out;
  std::vector<LeafRegion> found;
  if (use_depth) {
    for (const auto& cells : regionsOf(recessed, view.nu, view.nv)) {
      LeafRegion r = describe(cells, looks, view, cell);
      if (!leafShaped(r, view.floor, cell, o)) continue;
      out.push_back(observationOf(r, view, evidenceOf(r) | bit(DoorEvidence::kDepth)));
      found.push_back(std::move(r));
    }
  }
  if (use_colour && colour) {
    for (const auto& cells : regionsOf(coloured, view.nu, view.nv)) {
      LeafRegion r = describe(cells, looks, view, cell);
      if (!leafShaped(r, view.floor, cell, o)) continue;
      if (std::any_of(found.begin(), found.end(),
                      [&](const LeafRegion& f) { return overlaps(f, r); }))
        continue;
      out.push_back(observationOf(r, view, evidenceOf(r) | bit(DoorEvidence::kColour)));
    }
  }
  return out;
}

}  // namespace

DoorCues::DoorCues(const CameraIntrinsics& camera, const MappingOptions& options)
    : camera_(camera), options_(options) {
  options_.validate();
}

std::vector<DoorLeafObservation> DoorCues::find(const Frame& frame, const Pose& T_world_cam,
                                                const StructuralMap& map) const {
  if (options_.door_cues == "off" || frame.depth.empty()) return {};
  const std::vector<WallView> views = wallsInView(map, T_world_cam.translation(), options_);
  const auto grids = binPixels(frame, camera_, T_world_cam, views, options_);
  const bool colour = !frame.rgb.empty() && frame.rgb.size() == frame.depth.size();
  std::vector<DoorLeafObservation> out;
  for (std::size_t i = 0; i < views.size(); ++i) {
    for (auto& leaf : leavesOf(views[i], grids[i], colour, options_))
      out.push_back(std::move(leaf));
  }
  return out;
}

}  // namespace lintel::mapping
