#include "lintel/passages/door_extent.hpp"

#include <algorithm>
#include <cmath>

#include "lintel/core/angles.hpp"

namespace lintel::passages {

namespace {

// A leaf turned less than this from its wall meets the wall's face too obliquely to place its
// hinge by extending it.
constexpr double kMinSwing = degToRad(20.0);
// An opening's jamb this close (along the wall) to the hinge is the jamb the leaf hangs on.
constexpr double kJambTolerance = 0.15;
// A seen leaf end this far past the wall's face (into the wall: noise, a plane fitted slightly
// off) is pulled back onto it; farther, the face is not where the leaf meets the wall.
constexpr double kMaxOvershoot = 0.1;

Eigen::Vector3d horizontal(const Eigen::Vector3d& v, const Eigen::Vector3d& up) {
  return v - v.dot(up) * up;
}

// See-through cells of `e` in a u / v window: which side of a hinge an open door's opening lies.
int seeThroughCells(const WallEvidence& e, double u0, double u1, double v0, double v1) {
  int n = 0;
  for (int iu = e.index(std::min(u0, u1)); iu <= e.index(std::max(u0, u1)); ++iu) {
    for (int iv = e.index(v0); iv <= e.index(v1); ++iv) {
      const CellEvidence* c = e.find(iu, iv);
      if (c && c->see_through > c->solid) ++n;
    }
  }
  return n;
}

// The validated opening one of whose jambs is the hinge (the nearest such), or none.
const Opening* openingAtHinge(const std::vector<Opening>& openings, double u_hinge) {
  const Opening* best = nullptr;
  double best_gap = kJambTolerance;
  for (const Opening& o : openings) {
    if (o.verdict != OpeningVerdict::kPassage) continue;
    const double gap =
        std::min(std::abs(o.extent.u_min - u_hinge), std::abs(o.extent.u_max - u_hinge));
    if (gap < best_gap) best_gap = gap, best = &o;
  }
  return best;
}

}  // namespace

DoorExtent measureDoor(const mapping::MapDoor& door, const mapping::MapWall& wall,
                       const WallEvidence& ev, const std::vector<Opening>& openings,
                       double ground) {
  const Eigen::Vector3d& up = door.up;
  const mapping::Extent2d de = door.extent();
  const double v_mid = (de.v_min + de.v_max) / 2;
  const Eigen::Vector3d a = door.at(de.u_min, v_mid), b = door.at(de.u_max, v_mid);
  DoorExtent out;
  out.door = door.id;
  out.wall = wall.id;
  out.closed = door.closed();
  double top = de.v_max;
  if (out.closed) {
    out.hinge = a, out.free_edge = b;
    out.width = de.width();
    out.u_lo = std::min(ev.u(a), ev.u(b));
    out.u_hi = out.u_lo + out.width;
  } else {
    // The hinge end is the one nearer the wall; the leaf runs from it to its free edge.
    const bool a_near =
        std::abs(wall.plane.signedDistance(a)) < std::abs(wall.plane.signedDistance(b));
    const Eigen::Vector3d near = a_near ? a : b, far = a_near ? b : a;
    const Eigen::Vector3d t = horizontal(far - near, up).normalized();
    // The leaf hangs on the face on its own side of the wall (the centreline when only one face
    // was fitted: then the plane is that face).
    const double side = wall.plane.signedDistance(far) >= 0 ? 1.0 : -1.0;
    const double face = side * wall.thickness / 2;
    const double n_t = wall.plane.n.dot(t);
    out.hinge = near;
    if (std::abs(n_t) >= std::sin(kMinSwing)) {
      const double lambda = (face - wall.plane.signedDistance(near)) / n_t;
      if (lambda <= kMaxOvershoot) {
        out.hinge = near + lambda * t;
        out.hinge_on_wall = true;
      }
    }
    const double leaf_width = horizontal(far - out.hinge, up).norm();
    const double u_hinge = ev.u(out.hinge);
    double dir = ev.u(far) >= u_hinge ? 1.0 : -1.0;
    out.width = leaf_width;
    if (const Opening* o = openingAtHinge(openings, u_hinge)) {
      out.opening = true;
      dir = std::abs(o->extent.u_min - u_hinge) <= std::abs(o->extent.u_max - u_hinge) ? 1.0 : -1.0;
      out.width = std::max(leaf_width, o->width());
      top = std::max(top, o->extent.v_max);
    } else {
      // No opening at the hinge: the side the rays see through, else where the free edge
      // projects onto the wall (right for leaves opened under 90 degrees).
      const double v0 = ground + 0.3, v1 = ground + 1.8;
      const int plus = seeThroughCells(ev, u_hinge, u_hinge + out.width, v0, v1);
      const int minus = seeThroughCells(ev, u_hinge - out.width, u_hinge, v0, v1);
      if (std::max(plus, minus) >= 2 * std::min(plus, minus) + 5) dir = plus > minus ? 1.0 : -1.0;
    }
    out.free_edge = out.hinge + out.width * t;
    out.u_lo = std::min(u_hinge, u_hinge + dir * out.width);
    out.u_hi = std::max(u_hinge, u_hinge + dir * out.width);
  }
  // A door stands on the floor: its height runs from the ground to the highest top seen.
  out.height = std::max(de.height(), top - ground);
  out.centroid = (out.hinge + out.free_edge) / 2;
  out.centroid += (ground + out.height / 2 - up.dot(out.centroid)) * up;
  return out;
}

}  // namespace lintel::passages
