#include "lintel/sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <embree3/rtcore.h>

#include "lintel/core/angles.hpp"
#include "lintel/core/error.hpp"

namespace lintel::sim {

namespace {

constexpr double kPaneThickness = 0.01;
constexpr double kDecalThickness = 0.004;
constexpr double kArchStep = 0.04;    // width of the steps that approximate an arch, metres
constexpr double kNicheSkin = 0.005;  // the back of a niche: a thin box with the niche's instance

Eigen::Vector3f rgb(int r, int g, int b) { return Eigen::Vector3f(r, g, b) / 255.0f; }

// A small deterministic variation per element, so that neighbouring walls differ in tone.
Eigen::Vector3f tint(const Eigen::Vector3f& base, std::size_t i) {
  const float k = 0.9f + 0.1f * static_cast<float>((i * 2654435761u) % 97) / 97.0f;
  return (base * k).cwiseMin(1.0f);
}

Eigen::Vector3f wallAlbedo(std::size_t wi) { return tint(rgb(222, 214, 196), wi); }

struct Look {
  Material material;
  Eigen::Vector3f albedo;
};

// A finish as the renderer shades it; wall paint takes the host wall's own colour.
Look lookOf(const Finish& f, const Eigen::Vector3f& wall, std::size_t i) {
  switch (f.kind) {
    case FinishKind::kWood:
      return {Material::kWood, tint(rgb(140, 96, 60), i)};
    case FinishKind::kDarkWood:
      return {Material::kWood, tint(rgb(92, 58, 36), i)};
    case FinishKind::kLightWood:
      return {Material::kWood, tint(rgb(204, 168, 120), i)};
    case FinishKind::kPaint:
      return {Material::kPaint, (f.color / 255.0).cast<float>()};
    case FinishKind::kWallPaint:
      return {Material::kPaint, wall};
  }
  return {Material::kWood, rgb(140, 96, 60)};
}

class BoxBuilder {
 public:
  BoxBuilder(std::vector<OrientedBox>& boxes, std::vector<Surface>& surfaces)
      : boxes_(boxes), surfaces_(surfaces) {}

  std::uint32_t surface(const Surface& s) {
    surfaces_.push_back(s);
    return static_cast<std::uint32_t>(surfaces_.size() - 1);
  }
  void add(const Eigen::Vector3d& center, const Eigen::Matrix3d& axes, const Eigen::Vector3d& half,
           std::uint32_t surface) {
    if (half.minCoeff() <= 0.0) return;
    boxes_.push_back({center, axes, half, surface});
  }

 private:
  std::vector<OrientedBox>& boxes_;
  std::vector<Surface>& surfaces_;
};

Eigen::Matrix3d wallAxes(const Wall& w) {
  const Eigen::Vector2d t = w.direction(), n = w.normal();
  Eigen::Matrix3d axes;
  axes.col(0) = Eigen::Vector3d(t.x(), t.y(), 0.0);
  axes.col(1) = Eigen::Vector3d(n.x(), n.y(), 0.0);
  axes.col(2) = Eigen::Vector3d::UnitZ();
  return axes;
}

Eigen::Matrix3d yawAxes(double yaw) {
  Eigen::Matrix3d axes;
  axes.col(0) = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
  axes.col(1) = Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
  axes.col(2) = Eigen::Vector3d::UnitZ();
  return axes;
}

// The top of the cut an opening makes at position u along its wall (archways are curved).
double cutTop(const Opening& o, double u) {
  if (o.kind != OpeningKind::kArchway) return o.top();
  const double s = o.springHeight();
  const double x = (u - o.offset) / (o.width / 2);
  return s + (o.height - s) * std::sqrt(std::max(0.0, 1.0 - x * x));
}

// A niche cut into one face of a wall column: the wall is thinner over [bottom, top].
struct NicheCut {
  double bottom, top, depth;
  int side;
  std::uint32_t skin;  // surface of the niche's back
};

// The wall's cross-section [lo, hi] (across, from its centreline) at a height, and the niches
// that thin it there.
struct Slab {
  double lo, hi;
  std::vector<const NicheCut*> niches;
  bool operator==(const Slab& o) const { return lo == o.lo && hi == o.hi && niches == o.niches; }
};

Slab slabAt(const Wall& w, const std::vector<NicheCut>& niches, double z) {
  Slab slab{-w.thickness / 2, w.thickness / 2, {}};
  for (const NicheCut& n : niches) {
    if (z <= n.bottom || z >= n.top) continue;
    slab.niches.push_back(&n);
    if (n.side > 0)
      slab.hi = std::min(slab.hi, w.thickness / 2 - n.depth - kNicheSkin);
    else
      slab.lo = std::max(slab.lo, -w.thickness / 2 + n.depth + kNicheSkin);
  }
  return slab;
}

// Adds the solid parts of [u0, u1] x [0, H] that no opening cuts, as boxes; niches thin them.
void addWallColumn(BoxBuilder& b, const Wall& w, double elevation, double u0, double u1,
                   const std::vector<const Opening*>& cuts, const std::vector<NicheCut>& niches,
                   std::uint32_t surface) {
  const double um = (u0 + u1) / 2;
  std::vector<std::pair<double, double>> holes;
  for (const Opening* o : cuts) holes.emplace_back(o->bottom(), cutTop(*o, um));
  std::vector<double> zs = {0.0, w.height};
  for (const auto& [lo, hi] : holes) zs.push_back(lo), zs.push_back(hi);
  for (const NicheCut& n : niches) zs.push_back(n.bottom), zs.push_back(n.top);
  for (double& z : zs) z = std::clamp(z, 0.0, w.height);
  std::sort(zs.begin(), zs.end());
  zs.erase(std::unique(zs.begin(), zs.end()), zs.end());
  auto inHole = [&](double z) {
    return std::any_of(holes.begin(), holes.end(),
                       [&](const auto& h) { return z > h.first && z < h.second; });
  };
  const Eigen::Matrix3d axes = wallAxes(w);
  const Eigen::Vector2d n = w.normal();
  auto box = [&](double z0, double z1, double lo, double hi, std::uint32_t s) {
    const Eigen::Vector2d c2 = w.at(um) + n * ((lo + hi) / 2);
    b.add({c2.x(), c2.y(), elevation + (z0 + z1) / 2}, axes,
          {(u1 - u0) / 2, (hi - lo) / 2, (z1 - z0) / 2}, s);
  };
  auto solid = [&](double z0, double z1, const Slab& slab) {
    if (z1 - z0 < 1e-6) return;
    box(z0, z1, slab.lo, slab.hi, surface);
    for (const NicheCut* c : slab.niches) {
      const double back = w.thickness / 2 - c->depth;  // the niche's back, from the centreline
      if (c->side > 0)
        box(z0, z1, back - kNicheSkin, back, c->skin);
      else
        box(z0, z1, -back, -back + kNicheSkin, c->skin);
    }
  };
  // Consecutive solid intervals of the same cross-section make one box.
  double run_start = 0.0;
  std::optional<Slab> run;
  for (std::size_t k = 0; k + 1 < zs.size(); ++k) {
    const double zm = (zs[k] + zs[k + 1]) / 2;
    std::optional<Slab> here;
    if (!inHole(zm)) here = slabAt(w, niches, zm);
    if (here == run) continue;
    if (run) solid(run_start, zs[k], *run);
    run = here;
    run_start = zs[k];
  }
  if (run) solid(run_start, zs.back(), *run);
}

// The niches of wall wi, each with the surface of its back (the wall's look, its own instance).
std::vector<std::pair<const Niche*, NicheCut>> nichesOf(BoxBuilder& b, const FloorPlan& plan,
                                                        std::size_t wi) {
  std::vector<std::pair<const Niche*, NicheCut>> out;
  for (std::size_t i = 0; i < plan.niches.size(); ++i) {
    const Niche& n = plan.niches[i];
    if (n.wall != wi) continue;
    const std::uint32_t skin = b.surface(
        {SemanticClass::kWall, instance_id::niche(i), Material::kPlaster, wallAlbedo(wi)});
    out.push_back({&n, {n.bottom, n.bottom + n.height, n.depth, n.side, skin}});
  }
  return out;
}

void addWall(BoxBuilder& b, const FloorPlan& plan, std::size_t wi) {
  const Wall& w = plan.walls[wi];
  const double elevation = plan.storeys[w.storey].elevation;
  const std::uint32_t surface =
      b.surface({SemanticClass::kWall, instance_id::wall(wi), Material::kPlaster, wallAlbedo(wi)});
  std::vector<const Opening*> on_wall;
  std::vector<double> breaks = {-w.thickness / 2, w.length() + w.thickness / 2};
  for (const auto& o : plan.openings) {
    if (o.wall != wi) continue;
    on_wall.push_back(&o);
    breaks.push_back(o.offset - o.width / 2);
    breaks.push_back(o.offset + o.width / 2);
  }
  const auto niches = nichesOf(b, plan, wi);
  for (const auto& [n, cut] : niches) {
    breaks.push_back(n->offset - n->width / 2);
    breaks.push_back(n->offset + n->width / 2);
  }
  std::sort(breaks.begin(), breaks.end());
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double a = breaks[k], c = breaks[k + 1];
    if (c - a < 1e-6) continue;
    std::vector<const Opening*> cuts;
    bool arched = false;
    for (const Opening* o : on_wall) {
      const double m = (a + c) / 2;
      if (m > o->offset - o->width / 2 && m < o->offset + o->width / 2) {
        cuts.push_back(o);
        arched |= o->kind == OpeningKind::kArchway;
      }
    }
    std::vector<NicheCut> thinning;
    for (const auto& [n, cut] : niches) {
      const double m = (a + c) / 2;
      if (m > n->offset - n->width / 2 && m < n->offset + n->width / 2) thinning.push_back(cut);
    }
    const int steps = arched ? std::max(1, static_cast<int>(std::ceil((c - a) / kArchStep))) : 1;
    for (int s = 0; s < steps; ++s) {
      addWallColumn(b, w, elevation, a + (c - a) * s / steps, a + (c - a) * (s + 1) / steps, cuts,
                    thinning, surface);
    }
  }
}

void addOpeningContent(BoxBuilder& b, const FloorPlan& plan, std::size_t oi) {
  const Opening& o = plan.openings[oi];
  const Wall& w = plan.walls[o.wall];
  const double elevation = plan.storeys[w.storey].elevation;
  if (o.kind == OpeningKind::kWindow) {
    const std::uint32_t s = b.surface(
        {SemanticClass::kWindow, instance_id::opening(oi), Material::kGlass, rgb(200, 225, 245)});
    const Eigen::Vector2d c = w.at(o.offset);
    b.add({c.x(), c.y(), elevation + o.sill + o.height / 2}, wallAxes(w),
          {o.width / 2, kPaneThickness / 2, o.height / 2}, s);
  }
  if (o.kind != OpeningKind::kDoor) return;
  const Look look = lookOf(o.leaf.finish, wallAlbedo(o.wall), oi);
  const std::uint32_t s =
      b.surface({SemanticClass::kDoor, instance_id::opening(oi), look.material, look.albedo});
  const LeafPlacement leaf = leafPlacement(w, o);
  const Eigen::Vector2d leaf_dir = leaf.direction;
  const Eigen::Vector2d c = leaf.center();
  Eigen::Matrix3d axes;
  axes.col(0) = Eigen::Vector3d(leaf_dir.x(), leaf_dir.y(), 0);
  axes.col(1) = Eigen::Vector3d(-leaf_dir.y(), leaf_dir.x(), 0);
  axes.col(2) = Eigen::Vector3d::UnitZ();
  b.add({c.x(), c.y(), elevation + (o.height - 0.01) / 2}, axes,
        {o.width / 2 - 0.005, kLeafThickness / 2, (o.height - 0.01) / 2}, s);
}

// Lever handles on both faces of a leaf, near its free edge: a spindle out of the leaf and a
// lever pointing back towards the hinge. Labelled door with the leaf's instance: they move
// with the leaf, and a segmenter that misses the door misses them too.
void addHandles(BoxBuilder& b, const FloorPlan& plan, std::size_t oi) {
  const Opening& o = plan.openings[oi];
  if (o.kind != OpeningKind::kDoor || o.leaf.handle_height <= 0.0) return;
  const Wall& w = plan.walls[o.wall];
  const std::uint32_t s = b.surface(
      {SemanticClass::kDoor, instance_id::opening(oi), Material::kMetal, rgb(190, 190, 184)});
  const LeafPlacement leaf = leafPlacement(w, o);
  const Eigen::Vector2d a = leaf.direction, m(-a.y(), a.x());
  Eigen::Matrix3d axes;
  axes.col(0) = Eigen::Vector3d(a.x(), a.y(), 0);
  axes.col(1) = Eigen::Vector3d(m.x(), m.y(), 0);
  axes.col(2) = Eigen::Vector3d::UnitZ();
  const double z = plan.storeys[w.storey].elevation + o.leaf.handle_height;
  const double spindle_at = leaf.width - 0.065;  // from the hinge
  constexpr double kSpindle = 0.055, kLever = 0.12, kBar = 0.02;
  for (int side : {+1, -1}) {
    auto piece = [&](double along, double across, const Eigen::Vector3d& half) {
      const Eigen::Vector2d p = leaf.hinge + along * a + side * across * m;
      b.add({p.x(), p.y(), z}, axes, half, s);
    };
    const double face = kLeafThickness / 2;
    piece(spindle_at, face + kSpindle / 2, {kBar / 2, kSpindle / 2, kBar / 2});
    piece(spindle_at + kBar / 2 - kLever / 2, face + kSpindle + kBar / 2,
          {kLever / 2, kBar / 2, kBar / 2});
  }
}

// The casing of a door or doorway on both faces of its wall: jambs beside the opening and a
// head above it, standing proud of the face. Labelled wall with the wall's instance: it is trim
// fixed to the wall (a doorway has it too), and the door's ground-truth extent is the leaf's.
void addCasing(BoxBuilder& b, const FloorPlan& plan, std::size_t oi) {
  const Opening& o = plan.openings[oi];
  if (!o.casing.present()) return;
  const Wall& w = plan.walls[o.wall];
  const Look look = lookOf(o.casing.finish, wallAlbedo(o.wall), oi);
  const std::uint32_t s =
      b.surface({SemanticClass::kWall, instance_id::wall(o.wall), look.material, look.albedo});
  const double elevation = plan.storeys[w.storey].elevation;
  const double lo = o.offset - o.width / 2, hi = o.offset + o.width / 2, top = o.top();
  const double cw = o.casing.width, proud = o.casing.proud;
  for (int side : {+1, -1}) {
    const double across = side * (w.thickness / 2 + proud / 2);
    auto piece = [&](double u0, double u1, double z0, double z1) {
      const Eigen::Vector2d c = w.at((u0 + u1) / 2) + across * w.normal();
      b.add({c.x(), c.y(), elevation + (z0 + z1) / 2}, wallAxes(w),
            {(u1 - u0) / 2, proud / 2, (z1 - z0) / 2}, s);
    };
    piece(lo - cw, lo, 0.0, top);
    piece(hi, hi + cw, 0.0, top);
    piece(lo - cw, hi + cw, top, top + cw);
  }
}

Look objectLook(ObjectClass cls, std::size_t i) {
  switch (cls) {
    case ObjectClass::kCabinet:
      return {Material::kCabinet, tint(rgb(120, 124, 132), i)};
    case ObjectClass::kShelf:
      return {Material::kCabinet, tint(rgb(170, 130, 90), i)};
    case ObjectClass::kTable:
      return {Material::kTable, tint(rgb(150, 110, 70), i)};
    case ObjectClass::kWardrobe:
      return {Material::kWood, tint(rgb(176, 140, 100), i)};
    case ObjectClass::kTallCabinet:
      return {Material::kPaint, tint(rgb(214, 212, 204), i)};
  }
  return {Material::kCabinet, rgb(120, 124, 132)};
}

// Bar handles on the front (+across face) of a wardrobe (a pair at its middle, where its two
// doors meet) or a tall cabinet (one, near its edge): what makes their fronts look like leaves.
void addFrontHandles(BoxBuilder& b, const Object& obj, double elevation, std::uint32_t s) {
  std::vector<double> along;
  if (obj.cls == ObjectClass::kWardrobe) along = {-0.04, 0.04};
  if (obj.cls == ObjectClass::kTallCabinet) along = {obj.size.x() / 2 - 0.06};
  const Eigen::Matrix3d axes = yawAxes(degToRad(obj.yaw_deg));
  const Eigen::Vector3d base(obj.center.x(), obj.center.y(), elevation + 1.05);
  for (double u : along) {
    const Eigen::Vector3d c = base + u * axes.col(0) + (obj.size.y() / 2 + 0.015) * axes.col(1);
    b.add(c, axes, {0.01, 0.015, 0.14}, s);
  }
}

void addObject(BoxBuilder& b, const FloorPlan& plan, std::size_t i) {
  const Object& obj = plan.objects[i];
  const Look look = objectLook(obj.cls, i);
  const std::uint32_t s =
      b.surface({SemanticClass::kFurniture, instance_id::object(i), look.material, look.albedo});
  const double elevation = plan.storeys[obj.storey].elevation;
  b.add({obj.center.x(), obj.center.y(), elevation + obj.size.z() / 2},
        yawAxes(degToRad(obj.yaw_deg)), obj.size / 2, s);
  if (obj.cls == ObjectClass::kWardrobe || obj.cls == ObjectClass::kTallCabinet) {
    const std::uint32_t metal = b.surface(
        {SemanticClass::kFurniture, instance_id::object(i), Material::kMetal, rgb(190, 190, 184)});
    addFrontHandles(b, obj, elevation, metal);
  }
}

void addDecal(BoxBuilder& b, const FloorPlan& plan, std::size_t i) {
  const Decal& d = plan.decals[i];
  const Wall& w = plan.walls[d.wall];
  const bool board = d.kind == "whiteboard";
  const Eigen::Vector3f color =
      board ? rgb(245, 245, 240)
            : Eigen::Vector3f(rgb(200, 60, 50 + static_cast<int>(40 * (i % 5))));
  const std::uint32_t s = b.surface({SemanticClass::kOther, instance_id::decal(i),
                                     board ? Material::kWhiteboard : Material::kPoster, color});
  const Eigen::Vector2d c =
      w.at(d.offset) + d.side * (w.thickness / 2 + kDecalThickness / 2 + 0.001) * w.normal();
  const double elevation = plan.storeys[w.storey].elevation;
  b.add({c.x(), c.y(), elevation + d.bottom + d.height / 2}, wallAxes(w),
        {d.width / 2, kDecalThickness / 2, d.height / 2}, s);
}

void addFloorAndCeiling(BoxBuilder& b, const FloorPlan& plan, std::size_t si) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& w : plan.walls) {
    if (w.storey != si) continue;
    lo = lo.cwiseMin(w.start).cwiseMin(w.end);
    hi = hi.cwiseMax(w.start).cwiseMax(w.end);
  }
  if (!(lo.x() <= hi.x())) return;
  lo.array() -= 1.0;
  hi.array() += 1.0;
  const Storey& st = plan.storeys[si];
  const Eigen::Vector2d c = (lo + hi) / 2, h = (hi - lo) / 2;
  constexpr double kSlab = 0.1;
  const std::uint32_t fs = b.surface(
      {SemanticClass::kFloor, instance_id::floor(si), Material::kFloor, rgb(150, 140, 128)});
  const std::uint32_t cs = b.surface(
      {SemanticClass::kCeiling, instance_id::ceiling(si), Material::kCeiling, rgb(236, 236, 232)});
  b.add({c.x(), c.y(), st.elevation - kSlab / 2}, Eigen::Matrix3d::Identity(),
        {h.x(), h.y(), kSlab / 2}, fs);
  b.add({c.x(), c.y(), st.elevation + st.ceiling_height + kSlab / 2}, Eigen::Matrix3d::Identity(),
        {h.x(), h.y(), kSlab / 2}, cs);
}

}  // namespace

std::vector<OrientedBox> buildBoxes(const FloorPlan& plan, std::vector<Surface>& surfaces) {
  std::vector<OrientedBox> boxes;
  BoxBuilder b(boxes, surfaces);
  for (std::size_t i = 0; i < plan.walls.size(); ++i) addWall(b, plan, i);
  for (std::size_t i = 0; i < plan.openings.size(); ++i) {
    addOpeningContent(b, plan, i);
    addHandles(b, plan, i);
    addCasing(b, plan, i);
  }
  for (std::size_t i = 0; i < plan.objects.size(); ++i) addObject(b, plan, i);
  for (std::size_t i = 0; i < plan.decals.size(); ++i) addDecal(b, plan, i);
  for (std::size_t i = 0; i < plan.storeys.size(); ++i) addFloorAndCeiling(b, plan, i);
  return boxes;
}

// ---------------------------------------------------------------------------------------------

struct Scene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

Scene::Scene(const FloorPlan& plan) : impl_(std::make_unique<Impl>()) {
  boxes_ = buildBoxes(plan, surfaces_);
  // Default device settings: "threads=1" would make Embree cap TBB's global parallelism at
  // one thread (it installs a tbb::global_control), serialising all of Lintel.
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw Error("Embree: cannot create a device");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 8 * boxes_.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 12 * boxes_.size()));
  // Corner k has sign (+/-) on axis j given by bit j of k; each face is two triangles.
  static constexpr unsigned kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                            {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const OrientedBox& box = boxes_[i];
    for (unsigned k = 0; k < 8; ++k) {
      Eigen::Vector3d p = box.center;
      for (int j = 0; j < 3; ++j) p += ((k >> j) & 1 ? 1.0 : -1.0) * box.half[j] * box.axes.col(j);
      for (int j = 0; j < 3; ++j) vertices[3 * (8 * i + k) + j] = static_cast<float>(p[j]);
    }
    for (int f = 0; f < 6; ++f) {
      const unsigned base = static_cast<unsigned>(8 * i);
      unsigned* tri = indices + 3 * (12 * i + 2 * f);
      tri[0] = base + kFaces[f][0], tri[1] = base + kFaces[f][1], tri[2] = base + kFaces[f][2];
      tri[3] = base + kFaces[f][0], tri[4] = base + kFaces[f][2], tri[5] = base + kFaces[f][3];
    }
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
}

Scene::~Scene() = default;

RayHit Scene::cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_max) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin.x(), rh.ray.org_y = origin.y(), rh.ray.org_z = origin.z();
  rh.ray.dir_x = dir.x(), rh.ray.dir_y = dir.y(), rh.ray.dir_z = dir.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = t_max;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.flags = 0;
  rh.ray.time = 0.0f;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &context, &rh);
  RayHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.t = rh.ray.tfar;
  out.normal = Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
  out.surface = boxes_[rh.hit.primID / 12].surface;
  return out;
}

void Scene::cast8(const Eigen::Vector3f& origin, const float* dx, const float* dy, const float* dz,
                  const int* active, RayHit* hits) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(32) RTCRayHit8 rh;
  alignas(32) int valid[8];
  for (int k = 0; k < 8; ++k) {
    valid[k] = active[k] ? -1 : 0;
    rh.ray.org_x[k] = origin.x(), rh.ray.org_y[k] = origin.y(), rh.ray.org_z[k] = origin.z();
    rh.ray.dir_x[k] = dx[k], rh.ray.dir_y[k] = dy[k], rh.ray.dir_z[k] = dz[k];
    rh.ray.tnear[k] = 0.0f;
    rh.ray.tfar[k] = std::numeric_limits<float>::infinity();
    rh.ray.mask[k] = 0xFFFFFFFFu;
    rh.ray.flags[k] = 0;
    rh.ray.time[k] = 0.0f;
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect8(valid, impl_->scene, &context, &rh);
  for (int k = 0; k < 8; ++k) {
    RayHit& out = hits[k];
    out = RayHit{};
    if (!active[k] || rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
    out.hit = true;
    out.t = rh.ray.tfar[k];
    out.normal = Eigen::Vector3f(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]).normalized();
    out.surface = boxes_[rh.hit.primID[k] / 12].surface;
  }
}

}  // namespace lintel::sim
