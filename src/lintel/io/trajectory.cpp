#include "lintel/io/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"
#include "lintel/io/text_file.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {
constexpr double kQuaternionNormTolerance = 1e-3;
constexpr double kRotationTolerance = 1e-3;
}  // namespace

std::vector<StampedPose> readTumTrajectory(const fs::path& file) {
  std::vector<StampedPose> poses;
  for (const auto& line : readTokenLines(file)) {
    expectTokenCount(line, 8, file, "timestamp tx ty tz qx qy qz qw");
    double v[8];
    for (int i = 0; i < 8; ++i) v[i] = parseFiniteDouble(line.tokens[i], file, line.number, "value");
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) {
      std::ostringstream msg;
      msg << where(file, line.number) << ": quaternion is not unit (norm " << q.norm() << ")";
      throw ParseError(msg.str());
    }
    poses.push_back({v[0], poseFromTranslationQuaternion({v[1], v[2], v[3]}, q)});
  }
  std::stable_sort(poses.begin(), poses.end(),
                   [](const auto& a, const auto& b) { return a.timestamp < b.timestamp; });
  return poses;
}

void writeTumTrajectory(const fs::path& file, const std::vector<StampedPose>& poses) {
  writeFileAtomically(file, [&](std::ostream& out) {
    out << "# timestamp tx ty tz qx qy qz qw (camera-to-world)\n" << std::fixed;
    for (const auto& p : poses) {
      const Eigen::Quaterniond q(p.T_world_cam.linear());
      const Eigen::Vector3d t = p.T_world_cam.translation();
      out << std::setprecision(6) << p.timestamp << std::setprecision(7) << ' ' << t.x() << ' '
          << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w()
          << '\n';
    }
  });
}

Pose readPoseMatrixFile(const fs::path& file) {
  const auto lines = readTokenLines(file);
  if (lines.size() != 4) {
    throw ParseError(where(file) + ": expected a 4 x 4 matrix (4 lines), found " +
                     std::to_string(lines.size()) + " lines");
  }
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    expectTokenCount(lines[r], 4, file, "m0 m1 m2 m3");
    for (int c = 0; c < 4; ++c) {
      m(r, c) = parseFiniteDouble(lines[r].tokens[c], file, lines[r].number, "matrix entry");
    }
  }
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-9) || orthogonality > kRotationTolerance ||
      R.determinant() < 0.0) {
    throw ParseError(where(file, lines[0].number) + ": not a rigid transform (rotation block not orthonormal or last row not 0 0 0 1)");
  }
  // Re-orthonormalise the rotation, which text files store to a few digits only.
  return poseFromTranslationQuaternion(m.topRightCorner<3, 1>(), Eigen::Quaterniond(R));
}

long nearestPoseIndex(const std::vector<StampedPose>& poses, double t, double max_dt) {
  auto it = std::lower_bound(poses.begin(), poses.end(), t,
                             [](const StampedPose& p, double value) { return p.timestamp < value; });
  long best = -1;
  double best_dt = max_dt;
  for (auto cand : {it, it == poses.begin() ? it : std::prev(it)}) {
    if (cand == poses.end()) continue;
    const double dt = std::abs(cand->timestamp - t);
    if (dt <= best_dt) {
      best_dt = dt;
      best = static_cast<long>(cand - poses.begin());
    }
  }
  return best;
}

}  // namespace lintel::io
