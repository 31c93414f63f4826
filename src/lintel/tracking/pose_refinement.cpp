#include "lintel/tracking/pose_refinement.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "lintel/core/angles.hpp"

namespace lintel::tracking {

namespace {

constexpr double kChi2TwoDof = 5.991;      // 95 % gate of a 2-D Gaussian residual
constexpr double kHuberFeature = 2.447;    // sqrt(kChi2TwoDof), in sigmas
constexpr double kHuberDense = 2.0;        // in sigmas
constexpr double kHuberPhotometric = 2.0;  // in sigmas
// Gain and bias lean towards (1, 0) as if this many grey levels of spread were seen already,
// so that a patch of nearly uniform grey cannot fit an absurd gain.
constexpr double kGainPriorLevels = 10.0;
// A step below 10 micrometres and 10 microradians changes nothing that matters.
constexpr double kConvergedStep = 1e-5;
// The first stage's pose is kept when ICP finds at least this share of its correspondences there.
constexpr double kCoarseKeepRatio = 0.9;

double huberWeight(double whitened_norm, double k) {
  return whitened_norm <= k ? 1.0 : k / whitened_norm;
}

struct NormalEquations {
  Matrix6d H = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
};

// Adds the feature terms at T; returns how many are within the chi-square gate.
int addFeatures(const CameraIntrinsics& camera, const Pose& T,
                const std::vector<FeatureObservation>& features, NormalEquations& ne,
                std::vector<char>* inlier) {
  int inliers = 0;
  Eigen::Vector2d r;
  Eigen::Matrix<double, 2, 6> J;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const auto& f = features[i];
    const bool in_front = reprojectionResidual(camera, T, f.p_world, f.uv, r, &J);
    const double e2 = in_front ? r.squaredNorm() / (f.sigma_px * f.sigma_px) : 1e12;
    const bool is_inlier = e2 < kChi2TwoDof;
    inliers += is_inlier;
    if (inlier) (*inlier)[i] = is_inlier;
    if (!in_front) continue;
    const double w = huberWeight(std::sqrt(e2), kHuberFeature) / (f.sigma_px * f.sigma_px);
    ne.H.noalias() += w * J.transpose() * J;
    ne.g.noalias() += w * J.transpose() * r;
  }
  return inliers;
}

// Adds the ICP terms at T (re-associating every point); returns the number of correspondences.
int addDense(const Pose& T_world_cam, const RefinementInputs& in, const TrackingOptions& o,
             NormalEquations& ne, Matrix6d* information) {
  const Pose T_ref_cam = in.dense->T_world_ref.inverse() * T_world_cam;
  int matches = 0;
  DenseMatch m;
  Eigen::Matrix<double, 1, 6> J;
  for (const Eigen::Vector3d& p : *in.dense_points) {
    if (!associate(*in.dense->cloud, T_ref_cam, p, o.icp_max_distance, m)) continue;
    ++matches;
    const double r = pointToPlaneResidual(T_ref_cam, p, m.p_ref, m.n_ref, &J);
    // Both surfaces are noisy; the weight also discounts the points' correlated errors.
    const double sigma = std::sqrt(2.0) * depthSigma(m.q_ref.z(), o);
    const double w = o.icp_weight * huberWeight(std::abs(r) / sigma, kHuberDense) / (sigma * sigma);
    ne.H.noalias() += w * J.transpose() * J;
    ne.g.noalias() += w * J.transpose() * r;
    if (information) information->noalias() += w * J.transpose() * J;
  }
  return matches;
}

struct PhotometricSample {
  double value, ref_value;
  Eigen::Matrix<double, 1, 6> J;
};

// Least-squares gain and bias of the frame's values against the keyframe's, over the samples
// within 3 sigma of the current fit.
void fitGainBias(const std::vector<PhotometricSample>& samples, double sigma, double& gain,
                 double& bias) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& s : samples) {
    if (std::abs(s.value - (gain * s.ref_value + bias)) > 3.0 * sigma) continue;
    n += 1;
    sx += s.ref_value;
    sy += s.value;
    sxx += s.ref_value * s.ref_value;
    sxy += s.ref_value * s.value;
  }
  if (n < 10) return;
  const double mx = sx / n, my = sy / n;
  const double var = sxx / n - mx * mx, cov = sxy / n - mx * my;
  const double lambda = kGainPriorLevels * kGainPriorLevels;
  gain = std::clamp((cov + lambda) / (var + lambda), 0.5, 2.0);
  bias = my - gain * mx;
}

// Adds the photometric terms at T; returns the samples within the robust gate.
int addPhotometric(const Pose& T_world_cam, const RefinementInputs& in, const TrackingOptions& o,
                   bool fit, double& gain, double& bias, NormalEquations& ne,
                   Matrix6d* information) {
  const Pose T_cam_ref = T_world_cam.inverse() * in.dense->T_world_ref;
  const CameraIntrinsics& cam = in.dense->cloud->camera();
  std::vector<PhotometricSample> samples;
  samples.reserve(in.dense->photometric->size());
  for (const PhotometricPoint& p : *in.dense->photometric) {
    PhotometricSample s;
    double r;
    if (!photometricResidual(*in.image, cam, T_cam_ref, p.p_ref, 0.0, r, &s.J)) continue;
    s.value = r;
    s.ref_value = p.value;
    samples.push_back(s);
  }
  const double sigma = o.photometric_sigma;
  if (fit) fitGainBias(samples, sigma, gain, bias);
  int inliers = 0;
  for (const auto& s : samples) {
    const double r = s.value - (gain * s.ref_value + bias);
    inliers += std::abs(r) <= 3.0 * sigma;
    const double w = o.photometric_weight * huberWeight(std::abs(r) / sigma, kHuberPhotometric) /
                     (sigma * sigma);
    ne.H.noalias() += w * s.J.transpose() * s.J;
    ne.g.noalias() += w * s.J.transpose() * r;
    if (information) information->noalias() += w * s.J.transpose() * s.J;
  }
  return inliers;
}

// ICP correspondences at T, without accumulating anything.
int countDense(const Pose& T_world_cam, const RefinementInputs& in, const TrackingOptions& o) {
  const Pose T_ref_cam = in.dense->T_world_ref.inverse() * T_world_cam;
  int matches = 0;
  DenseMatch m;
  for (const Eigen::Vector3d& p : *in.dense_points)
    matches += associate(*in.dense->cloud, T_ref_cam, p, o.icp_max_distance, m);
  return matches;
}

void addPrior(const Pose& T, const Pose& prior, const TrackingOptions& o, NormalEquations& ne) {
  Matrix6d J;
  const Vector6d r = posePriorResidual(T, prior, &J);
  const double st = o.prior_translation_sigma, sr = degToRad(o.prior_rotation_sigma_deg);
  Vector6d w;
  w << 1 / (st * st), 1 / (st * st), 1 / (st * st), 1 / (sr * sr), 1 / (sr * sr), 1 / (sr * sr);
  ne.H.noalias() += J.transpose() * w.asDiagonal() * J;
  ne.g.noalias() += J.transpose() * w.asDiagonal() * r;
}

}  // namespace

bool reprojectionResidual(const CameraIntrinsics& camera, const Pose& T_world_cam,
                          const Eigen::Vector3d& p_world, const Eigen::Vector2d& uv,
                          Eigen::Vector2d& r, Eigen::Matrix<double, 2, 6>* J) {
  const Eigen::Matrix3d R_cw = T_world_cam.linear().transpose();
  const Eigen::Vector3d p = R_cw * (p_world - T_world_cam.translation());
  if (!(p.z() > 1e-6)) return false;
  const double iz = 1.0 / p.z();
  r << camera.fx * p.x() * iz + camera.cx - uv.x(), camera.fy * p.y() * iz + camera.cy - uv.y();
  if (J) {
    Eigen::Matrix<double, 2, 3> d_proj;
    d_proj << camera.fx * iz, 0, -camera.fx * p.x() * iz * iz, 0, camera.fy * iz,
        -camera.fy * p.y() * iz * iz;
    // p_cam(delta) = Exp(-w) (p_cam - v): d/dv = -I, d/dw = [p_cam]x.
    J->leftCols<3>() = -d_proj;
    J->rightCols<3>() = d_proj * skew(p);
  }
  return true;
}

double pointToPlaneResidual(const Pose& T_ref_cam, const Eigen::Vector3d& p_cam,
                            const Eigen::Vector3d& p_ref, const Eigen::Vector3d& n_ref,
                            Eigen::Matrix<double, 1, 6>* J) {
  const Eigen::Vector3d q = T_ref_cam * p_cam;
  if (J) {
    // q(delta) = R Exp(w) p + t + R v: d/dv = R, d/dw = -R [p]x.
    const Eigen::RowVector3d nR = n_ref.transpose() * T_ref_cam.linear();
    J->leftCols<3>() = nR;
    J->rightCols<3>() = -nR * skew(p_cam);
  }
  return n_ref.dot(q - p_ref);
}

bool photometricResidual(const GreyImage& image, const CameraIntrinsics& camera,
                         const Pose& T_cam_ref, const Eigen::Vector3d& p_ref, double expected,
                         double& r, Eigen::Matrix<double, 1, 6>* J) {
  const Eigen::Vector3d p = T_cam_ref * p_ref;
  if (!(p.z() > 1e-6)) return false;
  const double iz = 1.0 / p.z();
  const double u = camera.fx * p.x() * iz + camera.cx, v = camera.fy * p.y() * iz + camera.cy;
  if (!image.inside(u, v)) return false;
  double value;
  Eigen::Vector2d g;
  image.sample(u, v, value, g);
  r = value - expected;
  if (J) {
    Eigen::Matrix<double, 2, 3> d_proj;
    d_proj << camera.fx * iz, 0, -camera.fx * p.x() * iz * iz, 0, camera.fy * iz,
        -camera.fy * p.y() * iz * iz;
    const Eigen::RowVector3d gd = g.transpose() * d_proj;
    J->leftCols<3>() = -gd;
    J->rightCols<3>() = gd * skew(p);
  }
  return true;
}

Vector6d posePriorResidual(const Pose& T_world_cam, const Pose& T_prior, Matrix6d* J) {
  const Vector6d r = localCoordinates(T_prior, T_world_cam);
  if (J) {
    J->setZero();
    J->topLeftCorner<3, 3>() = T_prior.linear().transpose() * T_world_cam.linear();
    J->bottomRightCorner<3, 3>() = rightJacobianInverseSo3(r.tail<3>());
  }
  return r;
}

double depthSigma(double z, const TrackingOptions& options) {
  return options.depth_sigma_a + options.depth_sigma_b * z * z;
}

PoseRefinement refinePose(const Pose& T_init, const CameraIntrinsics& camera,
                          const RefinementInputs& in, const TrackingOptions& o) {
  PoseRefinement out;
  out.T_world_cam = T_init;
  const bool has_features = in.features && !in.features->empty();
  const bool has_dense =
      in.dense && in.dense->cloud && in.dense_points && !in.dense_points->empty();
  const bool has_photometric = in.dense && in.dense->cloud && in.dense->photometric &&
                               !in.dense->photometric->empty() && in.image && !in.image->empty() &&
                               o.photometric_weight > 0;
  if (!has_features && !has_dense && !has_photometric && !in.prior) return out;
  out.dense_points = has_dense ? static_cast<int>(in.dense_points->size()) : 0;
  out.photometric_points = has_photometric ? static_cast<int>(in.dense->photometric->size()) : 0;
  // One Gauss-Newton step at T; false when it has converged or failed.
  auto step = [&](Pose& T, bool with_dense) {
    NormalEquations ne;
    if (has_features) addFeatures(camera, T, *in.features, ne, nullptr);
    if (with_dense) addDense(T, in, o, ne, nullptr);
    if (has_photometric) addPhotometric(T, in, o, true, out.gain, out.bias, ne, nullptr);
    if (in.prior) addPrior(T, *in.prior, o, ne);
    // A touch of damping keeps the step finite when a direction has no information at all.
    ne.H.diagonal().array() += 1e-9 + 1e-6 * ne.H.diagonal().array();
    const Vector6d delta = ne.H.ldlt().solve(-ne.g);
    if (!delta.allFinite()) return false;
    T = orthonormalised(retract(T, delta));
    ++out.iterations;
    return delta.squaredNorm() >= kConvergedStep * kConvergedStep;
  };
  Pose T = T_init;
  // First the cheap terms alone: projective ICP barely moves along directions the geometry
  // leaves nearly free (a wall, a corridor) and would hold the pose wherever it starts, so the
  // features and the photometric term settle those directions before ICP joins.
  if (has_dense) out.dense_matches_initial = countDense(T, in, o);
  if (has_dense && (has_features || has_photometric) && o.refine_coarse_iterations > 0) {
    for (int it = 0; it < o.refine_coarse_iterations && step(T, false); ++it) {
    }
    // ... unless they lead the geometry astray (a lighting change, a wrong match): then ICP
    // starts from the initial pose after all.
    if (countDense(T, in, o) < kCoarseKeepRatio * out.dense_matches_initial) T = T_init;
  }
  for (int it = 0; it < o.refine_iterations && step(T, has_dense); ++it) {
  }
  out.T_world_cam = T;
  NormalEquations feature_terms, other_terms;
  if (has_features) {
    out.feature_inlier.assign(in.features->size(), 0);
    out.feature_inliers = addFeatures(camera, T, *in.features, feature_terms, &out.feature_inlier);
  }
  if (has_dense) out.dense_matches = addDense(T, in, o, other_terms, &out.dense_information);
  if (has_photometric) {
    out.photometric_matches =
        addPhotometric(T, in, o, false, out.gain, out.bias, other_terms, nullptr);
  }
  if (in.prior) addPrior(T, *in.prior, o, other_terms);
  out.odometry_information = other_terms.H;
  out.information = feature_terms.H + other_terms.H;
  return out;
}

}  // namespace lintel::tracking
