#pragma once
// The back end's structural factors (issue 14; docs/tracking.md "Structural factors"): walls,
// grounds and doors as plane landmarks beside the keyframe poses and map points of factors.hpp.
//
// A plane landmark is one parameter block of 4 doubles (n_x, n_y, n_z, d), n . x + d = 0 in the
// world, on the manifold S^2 x R (ceres::SphereManifold<3> for the unit normal, Euclidean for the
// offset): 3 degrees of freedom, as many as a plane has. Chosen over the alternatives because
// the normal cannot leave the unit sphere (a homogeneous 4-vector has a scale gauge the solver
// must be kept from), there is no singular direction (spherical angles have poles, and walls
// sit on the equator of an up-aligned frame while grounds sit on its poles), and the offset
// stays in metres so that a prior or a residual on it reads as a distance. The closest-point
// parameterisation (n d) of vS-Graphs is singular for planes through the origin, which the
// first keyframe's walls can be.
//
// Residuals are whitened like those of factors.hpp (divided by their sigma, or multiplied by a
// square-root information matrix), so one robust loss threshold fits all factors.
#include <ceres/ceres.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lintel/core/plane.hpp"
#include "lintel/core/pose.hpp"

namespace lintel::tracking {

using Matrix3x2d = Eigen::Matrix<double, 3, 2>;

/// Two unit vectors orthogonal to the unit vector n and to each other: the tangent plane of the
/// sphere at n, in which a normal's error is measured (radians, to first order).
inline Matrix3x2d tangentBasis(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  Matrix3x2d B;
  B.col(0) = n.cross(helper).normalized();
  B.col(1) = n.cross(B.col(0));
  return B;
}

/// The 4 doubles of a plane landmark block.
inline Eigen::Vector4d planeBlock(const Plane& p) { return {p.n.x(), p.n.y(), p.n.z(), p.d}; }
inline Plane planeOfBlock(const double* b) {
  return Plane{Eigen::Vector3d(b[0], b[1], b[2]).normalized(), b[3]};
}

/// The manifold of a plane landmark block: S^2 x R.
using PlaneManifold = ceres::ProductManifold<ceres::SphereManifold<3>, ceres::EuclideanManifold<1>>;

/// The information of a plane fit, in the tangent coordinates of PlaneObservationFactor
/// (2 normal angles about tangentBasis(n), radians; the offset d, metres): sum over the fit's
/// points p of J^T J / sigma^2 with J = [p^T B, 1], from the points' count, sum and sum of outer
/// products (a PlaneAccumulator's moments). `max_points` caps the count the information stands
/// for: neighbouring depth pixels share their errors (the sensor's bias, its smoothing), so
/// thousands of inliers are not thousands of independent measurements.
Eigen::Matrix3d planeFitInformation(const Plane& plane, double count, const Eigen::Vector3d& sum,
                                    const Eigen::Matrix3d& outer, double sigma, double max_points);

/// S with S^T S = information for a positive semi-definite 3 x 3 matrix (a degenerate direction
/// gets no weight).
Eigen::Matrix3d sqrtInformation3(const Eigen::Matrix3d& information);

/// A keyframe's observation of a plane landmark (wall, ground or door): the plane it fitted in
/// its camera frame against the landmark moved into that frame. With T_world_cam = (R, t), the
/// landmark (n_w, d_w) is n_c = R^T n_w, d_c = n_w . t + d_w in the camera. The residual is
/// S [B^T n_c; d_c - d_m], B the tangent basis at the measured normal n_m: two angles (radians,
/// to first order) and an offset (metres) whitened by the fit's square-root information S.
/// The measurement must be oriented like the landmark (n_m . n_c > 0; orientedLike() does it
/// when the problem is built); a landmark that turns past 90 degrees during the solve fails the
/// evaluation. Analytic Jacobians (it is the most numerous of the
/// structural factors), checked against numeric differentiation in
/// tests/tracking/test_structure_factors.cpp. Parameter blocks: q_world_cam (4, x y z w),
/// t_world_cam (3), plane (4).
class PlaneObservationFactor final : public ceres::SizedCostFunction<3, 4, 3, 4> {
 public:
  PlaneObservationFactor(const Plane& measured_in_camera, const Eigen::Matrix3d& sqrt_information);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  /// The residual before whitening (angles, offset) at the given blocks.
  Eigen::Vector3d error(const double* q_world_cam, const double* t_world_cam,
                        const double* plane) const;

 private:
  Eigen::Vector3d n_m_;
  double d_m_;
  Matrix3x2d B_;
  Eigen::Matrix3d S_;
};

/// A plane fit and its information (planeFitInformation's coordinates) moved from the camera
/// frame it was made in to another frame of the same body, T_to_from mapping points of `from`
/// into `to`: the tracker files a mapped keyframe's observation on its reference keyframe.
struct PlaneFitInFrame {
  Plane plane;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
};
PlaneFitInFrame movePlaneFit(const PlaneFitInFrame& fit, const Pose& T_to_from);

/// `measured` flipped if needed so that its normal agrees with the landmark's seen from the
/// camera at T_world_cam.
Plane orientedLike(const Plane& measured_in_camera, const Plane& landmark_world,
                   const Pose& T_world_cam);
/// The same for a fit with its information, which flips with it: the tangent coordinates of
/// (-n, -d) are e' = F e with F = blockdiag(-B'^T B, -1), so the information is F^-T I F^-1.
PlaneFitInFrame orientedLike(const PlaneFitInFrame& measured_in_camera, const Plane& landmark_world,
                             const Pose& T_world_cam);

/// Equation 1 of the method as a soft constraint: a closed door's plane agrees with its host
/// wall's. Residual (4): (s n_door - n_wall) / sigma_angle (3, radians to first order) and the
/// two planes' signed distances at the door's centre c compared, (pi_wall(c) - s pi_door(c)) /
/// sigma_offset (metres), with s = +-1 the orientation that makes the normals agree (fixed at
/// construction). The sigmas are tau_theta and tau_d: a door at the edge of closed costs one
/// sigma. Automatic differentiation. Parameter blocks: door plane (4), wall plane (4).
struct ClosedDoorInWallFactor {
  static constexpr int kResiduals = 4;

  ClosedDoorInWallFactor(const Eigen::Vector3d& door_centre, double orientation, double sigma_angle,
                         double sigma_offset)
      : c(door_centre),
        s(orientation < 0 ? -1.0 : 1.0),
        inv_sigma_angle(1.0 / sigma_angle),
        inv_sigma_offset(1.0 / sigma_offset) {}

  template <typename T>
  bool operator()(const T* door, const T* wall, T* residual) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> n_door(door), n_wall(wall);
    const Eigen::Matrix<T, 3, 1> cc = c.cast<T>();
    for (int i = 0; i < 3; ++i) residual[i] = (T(s) * n_door[i] - n_wall[i]) * T(inv_sigma_angle);
    const T wall_at_c = n_wall.dot(cc) + wall[3];
    const T door_at_c = T(s) * (n_door.dot(cc) + door[3]);
    residual[3] = (wall_at_c - door_at_c) * T(inv_sigma_offset);
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector3d& door_centre, double orientation,
                                     double sigma_angle, double sigma_offset) {
    return new ceres::AutoDiffCostFunction<ClosedDoorInWallFactor, kResiduals, 4, 4>(
        new ClosedDoorInWallFactor(door_centre, orientation, sigma_angle, sigma_offset));
  }

  Eigen::Vector3d c;
  double s, inv_sigma_angle, inv_sigma_offset;
};

/// An open door's hinge edge lies on its wall: the hinge's two ends, measured in the camera frame
/// of the keyframe that saw the door best (its anchor), moved into the world by that keyframe's
/// pose, lie on both the wall's plane and the door's. Residual (4): pi_wall(h_k) / sigma and
/// pi_door(h_k) / sigma for the bottom and top ends (metres / sigma). Ties the anchor's pose, the
/// wall and the door: a door swung about a hinge that drifted off its wall pulls them back
/// together. Automatic differentiation. Parameter blocks: anchor q_world_cam (4), anchor
/// t_world_cam (3), door plane (4), wall plane (4).
struct HingeOnWallFactor {
  static constexpr int kResiduals = 4;

  HingeOnWallFactor(const Eigen::Vector3d& hinge_bottom_cam, const Eigen::Vector3d& hinge_top_cam,
                    double sigma)
      : h0(hinge_bottom_cam), h1(hinge_top_cam), inv_sigma(1.0 / sigma) {}

  template <typename T>
  bool operator()(const T* q_data, const T* t_data, const T* door, const T* wall,
                  T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q(q_data);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(t_data), n_door(door), n_wall(wall);
    const Eigen::Matrix<T, 3, 1> ends[2] = {q * h0.cast<T>() + t, q * h1.cast<T>() + t};
    for (int k = 0; k < 2; ++k) {
      residual[2 * k] = (n_wall.dot(ends[k]) + wall[3]) * T(inv_sigma);
      residual[2 * k + 1] = (n_door.dot(ends[k]) + door[3]) * T(inv_sigma);
    }
    return true;
  }

  static ceres::CostFunction* create(const Eigen::Vector3d& hinge_bottom_cam,
                                     const Eigen::Vector3d& hinge_top_cam, double sigma) {
    return new ceres::AutoDiffCostFunction<HingeOnWallFactor, kResiduals, 4, 3, 4, 4>(
        new HingeOnWallFactor(hinge_bottom_cam, hinge_top_cam, sigma));
  }

  Eigen::Vector3d h0, h1;
  double inv_sigma;
};

}  // namespace lintel::tracking
