#include "lintel/mapping/gravity.hpp"

#include <cmath>
#include <sstream>

#include "lintel/core/angles.hpp"
#include "lintel/core/error.hpp"

namespace lintel::mapping {

Eigen::Vector3d axisFromName(const std::string& name) {
  if (name.size() == 2 && (name[0] == '+' || name[0] == '-') && name[1] >= 'x' && name[1] <= 'z') {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    v[name[1] - 'x'] = name[0] == '+' ? 1.0 : -1.0;
    return v;
  }
  throw ConfigError("gravity prior '" + name + "' is not one of +x -x +y -y +z -z");
}

Gravity::Gravity(const std::string& prior)
    : prior_(prior == "auto" ? std::nullopt : std::optional<Eigen::Vector3d>(axisFromName(prior))),
      up_(prior_.value_or(Eigen::Vector3d::UnitZ())) {}

void Gravity::updateFromCamera(const Pose& T_world_cam) {
  if (from_ground_) return;
  camera_sum_ += -T_world_cam.linear().col(1);
  const Eigen::Vector3d camera_up = camera_sum_.normalized();
  up_ = prior_ && camera_up.dot(*prior_) > std::cos(degToRad(45.0)) ? *prior_ : camera_up;
}

void Gravity::updateFromPlanes(const std::vector<perception::PlaneSegment>& segments) {
  if (from_ground_ || segments.empty()) return;
  const Eigen::Vector3d guess = plane_sum_.norm() > 0 ? plane_sum_.normalized() : up_;
  const double cos_parallel = std::cos(degToRad(10.0)),
               sin_perpendicular = std::sin(degToRad(10.0));
  auto score = [&](const Eigen::Vector3d& c) {
    double total = 0;
    for (const auto& s : segments) {
      const double a = std::abs(s.plane.n.dot(c));
      if (a > cos_parallel || a < sin_perpendicular) total += static_cast<double>(s.points.size());
    }
    return total;
  };
  Eigen::Vector3d best = guess;
  double best_score = score(guess);
  for (const auto& s : segments) {
    Eigen::Vector3d n = s.plane.n.dot(guess) < 0 ? Eigen::Vector3d(-s.plane.n) : s.plane.n;
    if (n.dot(up_) < std::cos(degToRad(40.0))) continue;
    const double sc = score(n);
    if (sc > best_score) best = n, best_score = sc;
  }
  plane_sum_ += best * best_score;
  up_ = plane_sum_.normalized();
}

std::optional<std::string> Gravity::update(const std::vector<perception::PlaneSegment>& segments,
                                           const Eigen::Vector3d& camera) {
  const perception::PlaneSegment* largest = nullptr;
  for (const auto& s : segments) {
    if (s.cls == SemanticClass::kFloor && (!largest || s.points.size() > largest->points.size()))
      largest = &s;
  }
  if (!largest) return std::nullopt;
  Eigen::Vector3d n = largest->plane.n;
  if (n.dot(camera - largest->centroid) < 0) n = -n;  // the camera is above the ground
  // Weighted running mean: one keyframe's floor does not swing the estimate.
  sum_ += n * static_cast<double>(largest->points.size());
  const bool first = !from_ground_;
  up_ = sum_.normalized();
  from_ground_ = true;
  if (!first || !prior_) return std::nullopt;  // only a prior the user gave can be contradicted
  const double disagreement = radToDeg(std::acos(std::clamp(up_.dot(*prior_), -1.0, 1.0)));
  if (disagreement > 30.0) {
    std::ostringstream msg;
    msg << "gravity: the ground's normal (" << up_.x() << ", " << up_.y() << ", " << up_.z()
        << ") is " << disagreement << " degrees from mapping.gravity_prior; using the ground";
    return msg.str();
  }
  return std::nullopt;
}

}  // namespace lintel::mapping
