// The pose refinement's residuals (analytic Jacobians against central differences on random
// poses) and the refinement itself on toy problems with a known answer.
#include <cmath>
#include <functional>
#include <random>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "lintel/tracking/dense.hpp"
#include "lintel/tracking/pose_refinement.hpp"
#include "lintel/tracking/se3.hpp"

namespace lintel::tracking {
namespace {

const CameraIntrinsics kCamera{640, 480, 525.0, 520.0, 319.5, 239.5, 5000.0};

Pose randomPose(std::mt19937& rng, double translation, double angle) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vector6d d;
  for (int i = 0; i < 6; ++i) d[i] = n(rng) * (i < 3 ? translation : angle);
  return retract(Pose::Identity(), d);
}

// d f(T (+) delta) / d delta at 0 by central differences.
Eigen::MatrixXd numericJacobian(const std::function<Eigen::VectorXd(const Pose&)>& f, const Pose& T,
                                double h = 1e-6) {
  const Eigen::VectorXd f0 = f(T);
  Eigen::MatrixXd J(f0.size(), 6);
  for (int k = 0; k < 6; ++k) {
    Vector6d d = Vector6d::Zero();
    d[k] = h;
    J.col(k) = (f(retract(T, d)) - f(retract(T, -d))) / (2 * h);
  }
  return J;
}

void expectClose(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric, double rel) {
  const double scale = std::max(1.0, numeric.cwiseAbs().maxCoeff());
  EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), rel * scale) << "analytic\n"
                                                                     << analytic << "\nnumeric\n"
                                                                     << numeric;
}

TEST(Se3, RetractAndLocalCoordinatesAreInverse) {
  std::mt19937 rng(1);
  for (int i = 0; i < 20; ++i) {
    const Pose a = randomPose(rng, 1.0, 0.8), b = randomPose(rng, 1.0, 0.8);
    const Pose b2 = retract(a, localCoordinates(a, b));
    EXPECT_LT((b2.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(PoseRefinementJacobians, Reprojection) {
  std::mt19937 rng(2);
  for (int i = 0; i < 20; ++i) {
    const Pose T = randomPose(rng, 0.5, 0.3);
    const Eigen::Vector3d p_world =
        T * Eigen::Vector3d(0.3 * (i % 5 - 2), 0.2 * (i % 3 - 1), 1.0 + 0.2 * i);
    const Eigen::Vector2d uv(300.0, 200.0);
    Eigen::Vector2d r;
    Eigen::Matrix<double, 2, 6> J;
    ASSERT_TRUE(reprojectionResidual(kCamera, T, p_world, uv, r, &J));
    auto f = [&](const Pose& X) {
      Eigen::Vector2d rr;
      reprojectionResidual(kCamera, X, p_world, uv, rr);
      return Eigen::VectorXd(rr);
    };
    expectClose(J, numericJacobian(f, T), 1e-6);
  }
}

TEST(PoseRefinementJacobians, PointToPlane) {
  std::mt19937 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Pose T_ref_cam = randomPose(rng, 0.3, 0.2);
    const Eigen::Vector3d p_cam(0.1 * i - 1.0, 0.3, 2.0);
    const Eigen::Vector3d n = Eigen::Vector3d(0.2, -0.5, -1.0).normalized();
    const Eigen::Vector3d p_ref(0.0, 0.1, 2.2);
    Eigen::Matrix<double, 1, 6> J;
    pointToPlaneResidual(T_ref_cam, p_cam, p_ref, n, &J);
    auto f = [&](const Pose& X) {
      Eigen::VectorXd r(1);
      r[0] = pointToPlaneResidual(X, p_cam, p_ref, n);
      return r;
    };
    expectClose(J, numericJacobian(f, T_ref_cam), 1e-6);
  }
}

TEST(PoseRefinementJacobians, Prior) {
  std::mt19937 rng(4);
  for (int i = 0; i < 20; ++i) {
    const Pose prior = randomPose(rng, 1.0, 0.5);
    const Pose T = retract(prior, localCoordinates(Pose::Identity(), randomPose(rng, 0.1, 0.4)));
    Matrix6d J;
    posePriorResidual(T, prior, &J);
    auto f = [&](const Pose& X) { return Eigen::VectorXd(posePriorResidual(X, prior)); };
    expectClose(J, numericJacobian(f, T), 1e-6);
  }
}

// A grey ramp at half resolution: bilinear interpolation and the Sobel gradient are both exact
// on it, so central differences test the chain of the Jacobian (gradient, projection, pose).
GreyImage rampImage(int w, int h) {
  cv::Mat m(h, w, CV_32FC1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) m.at<float>(v, u) = static_cast<float>(60.0 + 0.8 * u - 0.5 * v);
  }
  return GreyImage::fromHalfResolution(m);
}

TEST(PoseRefinementJacobians, Photometric) {
  const GreyImage image = rampImage(320, 240);
  const CameraIntrinsics half{320, 240, 262.5, 260.0, 159.5, 119.5, 5000.0};
  std::mt19937 rng(5);
  int checked = 0;
  for (int i = 0; i < 30; ++i) {
    const Pose T_cam_ref = randomPose(rng, 0.05, 0.05);
    const Eigen::Vector3d p_ref(0.05 * (i % 7) - 0.15, 0.04 * (i % 5) - 0.1, 1.5 + 0.05 * i);
    double r;
    Eigen::Matrix<double, 1, 6> J;
    if (!photometricResidual(image, half, T_cam_ref, p_ref, 100.0, r, &J)) continue;
    // The increment is on T_world_cam = T_world_ref T_cam_ref^-1; with T_world_ref = I,
    // T_cam_ref(delta) = (T_world_cam (+) delta)^-1.
    const Pose T_world_cam = T_cam_ref.inverse();
    auto f = [&](const Pose& X) {
      Eigen::VectorXd rr(1);
      photometricResidual(image, half, X.inverse(), p_ref, 100.0, rr[0]);
      return rr;
    };
    // The image is float: a step of 1e-4 keeps its rounding out of the differences.
    expectClose(J, numericJacobian(f, T_world_cam, 1e-4), 1e-3);
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

// Features only: 80 points seen from a known pose with 0.3 px noise, refined from a pose 5 cm
// and 3 degrees off.
TEST(RefinePose, FeaturesRecoverAKnownPose) {
  std::mt19937 rng(6);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::uniform_real_distribution<double> u(-1.5, 1.5), z(1.0, 5.0);
  const Pose truth = randomPose(rng, 1.0, 0.5);
  std::vector<FeatureObservation> obs;
  for (int i = 0; i < 80; ++i) {
    const Eigen::Vector3d p_cam(u(rng), u(rng), z(rng));
    FeatureObservation o;
    o.p_world = truth * p_cam;
    o.uv = kCamera.project(p_cam) + Eigen::Vector2d(noise(rng), noise(rng));
    o.sigma_px = 1.0;
    obs.push_back(o);
  }
  // Two gross outliers, which the robust loss must not follow.
  obs[0].uv += Eigen::Vector2d(40, -25);
  obs[1].uv += Eigen::Vector2d(-30, 35);
  Vector6d off;
  off << 0.04, -0.03, 0.02, 0.03, -0.04, 0.02;
  RefinementInputs in;
  in.features = &obs;
  const PoseRefinement r = refinePose(retract(truth, off), kCamera, in, TrackingOptions{});
  EXPECT_LT(translationDistance(r.T_world_cam, truth), 2e-3);
  EXPECT_LT(rotationAngle(r.T_world_cam, truth), 1e-3);
  EXPECT_EQ(r.feature_inliers, 78);
  EXPECT_FALSE(r.feature_inlier[0]);
  EXPECT_FALSE(r.feature_inlier[1]);
}

// The corner of a room (floor and two walls) as an organised cloud seen from a reference pose.
cv::Mat cornerDepth(const CameraIntrinsics& cam, const Pose& T_room_cam) {
  cv::Mat depth(cam.height, cam.width, CV_32FC1, cv::Scalar(0));
  const Pose T_cam_room = T_room_cam.inverse();
  // Planes x = 0, y = 0 (walls), z = 0 (floor) of the room, as n . p = 0.
  const Eigen::Vector3d normals[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                      Eigen::Vector3d::UnitZ()};
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d ray_cam = cam.backProject(u, v, 1.0);
      const Eigen::Vector3d o = T_room_cam.translation(), d = T_room_cam.linear() * ray_cam;
      double best = 1e9;
      for (const auto& n : normals) {
        const double denom = n.dot(d);
        if (std::abs(denom) < 1e-9) continue;
        const double t = -n.dot(o) / denom;
        const Eigen::Vector3d p = o + t * d;
        if (t > 0 && t < best && (p.array() >= -1e-9).all()) best = t;
      }
      if (best < 1e8) depth.at<float>(v, u) = static_cast<float>((T_cam_room * (o + best * d)).z());
    }
  }
  return depth;
}

// ICP only: a frame of a room corner against the reference view of it, from 3 cm and 2 degrees
// off; the corner fixes all six degrees of freedom.
TEST(RefinePose, IcpAlignsARoomCorner) {
  const CameraIntrinsics cam{160, 120, 131.25, 131.25, 79.5, 59.5, 5000.0};
  // Looking into the corner from (2.5, 2.2, 1.4), down and towards the origin.
  const Eigen::Vector3d eye(2.5, 2.2, 1.4), target(0.2, 0.2, 0.3);
  const Eigen::Vector3d z = (target - eye).normalized(),
                        x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Pose T_ref = Pose::Identity();
  T_ref.linear() << x, z.cross(x), z;
  T_ref.translation() = eye;
  Vector6d motion;
  motion << 0.05, -0.02, 0.03, 0.02, 0.03, -0.01;
  const Pose T_cur = retract(T_ref, motion);
  TrackingOptions o;
  OrganisedCloud ref = OrganisedCloud::fromDepth(cornerDepth(cam, T_ref), cam, 0.1, 10.0, 0.2);
  ref.computeNormals(0.2);
  const OrganisedCloud cur =
      OrganisedCloud::fromDepth(cornerDepth(cam, T_cur), cam, 0.1, 10.0, 0.2);
  const std::vector<Eigen::Vector3d> points = cur.sample(1);
  const DenseReference dense{&ref, T_ref, nullptr};
  RefinementInputs in;
  in.dense = &dense;
  in.dense_points = &points;
  o.refine_iterations = 20;
  Vector6d off;
  off << 0.03, 0.02, -0.02, 0.02, -0.03, 0.02;
  const PoseRefinement r = refinePose(retract(T_cur, off), cam, in, o);
  EXPECT_LT(translationDistance(r.T_world_cam, T_cur), 2e-3);
  EXPECT_LT(rotationAngle(r.T_world_cam, T_cur), 2e-3);
  EXPECT_GT(r.dense_matches, static_cast<int>(points.size()) * 8 / 10);
  // Three planes: the ICP information has no weak direction.
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(r.dense_information);
  EXPECT_GT(eig.eigenvalues()[0], 1e-3 * eig.eigenvalues()[5]);
}

// One wall alone leaves three directions free; the prior decides them, ICP the rest.
TEST(RefinePose, PriorDecidesWhatAWallLeavesFree) {
  const CameraIntrinsics cam{160, 120, 131.25, 131.25, 79.5, 59.5, 5000.0};
  cv::Mat wall(cam.height, cam.width, CV_32FC1, cv::Scalar(2.0f));  // fronto-parallel at 2 m
  OrganisedCloud ref = OrganisedCloud::fromDepth(wall, cam, 0.1, 10.0, 0.2);
  ref.computeNormals(0.2);
  const std::vector<Eigen::Vector3d> points = ref.sample(1);
  const DenseReference dense{&ref, Pose::Identity(), nullptr};
  Vector6d off;
  off << 0.02, -0.03, 0.04, 0.01, 0.02, -0.03;  // along the wall, off it, and tilted
  const Pose prior = Pose::Identity();
  RefinementInputs in;
  in.dense = &dense;
  in.dense_points = &points;
  in.prior = &prior;
  TrackingOptions o;
  o.refine_iterations = 20;
  const PoseRefinement r = refinePose(retract(prior, off), cam, in, o);
  const Vector6d d = localCoordinates(prior, r.T_world_cam);
  // ICP fixes the distance (z) and the tilts (about x and y) precisely ...
  EXPECT_LT(std::abs(d[2]), 1e-4);
  EXPECT_LT(std::abs(d[3]), 1e-4);
  EXPECT_LT(std::abs(d[4]), 1e-4);
  // ... and the prior pulls the free ones (x, y, roll) back to the prediction.
  EXPECT_LT(std::abs(d[0]), 1e-3);
  EXPECT_LT(std::abs(d[1]), 1e-3);
  EXPECT_LT(std::abs(d[5]), 1e-3);
}

TEST(OrganisedCloud, NormalsOfAPlaneAreExactAndFaceTheCamera) {
  const CameraIntrinsics cam{160, 120, 131.25, 131.25, 79.5, 59.5, 5000.0};
  // The plane z = 2 + 0.5 x seen by a camera at the origin: depth z = 2 / (1 - 0.5 x / z).
  cv::Mat depth(cam.height, cam.width, CV_32FC1);
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const double rx = (u - cam.cx) / cam.fx;
      depth.at<float>(v, u) = static_cast<float>(2.0 / (1.0 - 0.5 * rx));
    }
  }
  OrganisedCloud c = OrganisedCloud::fromDepth(depth, cam, 0.1, 10.0, 0.05);
  c.computeNormals(0.05);
  const Eigen::Vector3d expected = Eigen::Vector3d(0.5, 0.0, -1.0).normalized();
  int checked = 0;
  for (int v = 0; v < c.height(); ++v) {
    for (int u = 0; u < c.width(); ++u) {
      if (!c.hasNormal(u, v)) continue;
      EXPECT_LT((c.normal(u, v).cast<double>() - expected).norm(), 1e-3);
      ++checked;
    }
  }
  EXPECT_GT(checked, c.width() * c.height() * 8 / 10);
}

}  // namespace
}  // namespace lintel::tracking
