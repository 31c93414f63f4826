#include <gtest/gtest.h>

#include "lintel/core/camera.hpp"
#include "lintel/core/pose.hpp"

namespace lintel {
namespace {

TEST(Camera, BackProjectThenProjectIsIdentity) {
  const CameraIntrinsics cam{640, 480, 585.0, 580.0, 320.0, 240.0, 1000.0};
  const Eigen::Vector3d p = cam.backProject(100.0, 50.0, 2.5);
  EXPECT_NEAR(p.z(), 2.5, 1e-15);
  EXPECT_NEAR(p.x(), (100.0 - 320.0) * 2.5 / 585.0, 1e-12);
  const Eigen::Vector2d uv = cam.project(p);
  EXPECT_NEAR(uv.x(), 100.0, 1e-9);
  EXPECT_NEAR(uv.y(), 50.0, 1e-9);
  EXPECT_TRUE(cam.isValid());
  EXPECT_FALSE((CameraIntrinsics{640, 480, 0.0, 1.0, 0.0, 0.0, 1000.0}.isValid()));
}

TEST(Pose, DistancesBetweenPoses) {
  const Pose a = poseFromTranslationQuaternion({0, 0, 0}, Eigen::Quaterniond::Identity());
  const Pose b = poseFromTranslationQuaternion(
      {3, 4, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
  EXPECT_NEAR(translationDistance(a, b), 5.0, 1e-12);
  EXPECT_NEAR(rotationAngle(a, b), 0.3, 1e-12);
}

}  // namespace
}  // namespace lintel
