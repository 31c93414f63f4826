#include "lintel/io/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"
#include "lintel/io/text_file.hpp"

namespace lintel::io {
namespace fs = std::filesystem;

namespace {
constexpr double kQuaternionNormTolerance = 1e-3;
constexpr double kRotationTolerance = 1e-3;
}  // namespace

namespace {

// One trajectory line as written: the timestamp and the seven pose values.
struct PoseLine {
  std::array<double, 8> values;
  std::size_t line;
  double timestamp() const { return values[0]; }
};

// Two different poses at one timestamp leave the frame's pose to chance: an error naming both
// lines. A line repeated exactly is harmless and read once.
std::vector<PoseLine> dropRepeatedLines(std::vector<PoseLine> lines, const fs::path& file) {
  std::stable_sort(lines.begin(), lines.end(),
                   [](const auto& a, const auto& b) { return a.timestamp() < b.timestamp(); });
  std::vector<PoseLine> out;
  for (const PoseLine& l : lines) {
    if (!out.empty() && out.back().timestamp() == l.timestamp()) {
      if (out.back().values == l.values) continue;
      const auto [first, second] = std::minmax(out.back().line, l.line);
      std::ostringstream msg;
      msg << std::fixed << std::setprecision(6) << where(file, second)
          << ": a second, different pose at timestamp " << l.timestamp() << " (first on line "
          << first << ")";
      throw ParseError(msg.str());
    }
    out.push_back(l);
  }
  return out;
}

}  // namespace

std::vector<StampedPose> readTumTrajectory(const fs::path& file) {
  std::vector<PoseLine> lines;
  for (const auto& line : readTokenLines(file)) {
    expectTokenCount(line, 8, file, "timestamp tx ty tz qx qy qz qw");
    PoseLine l{{}, line.number};
    for (int i = 0; i < 8; ++i) {
      l.values[i] = parseFiniteDouble(line.tokens[i], file, line.number, "value");
    }
    const Eigen::Quaterniond q(l.values[7], l.values[4], l.values[5], l.values[6]);
    if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) {
      std::ostringstream msg;
      msg << where(file, line.number) << ": quaternion is not unit (norm " << q.norm() << ")";
      throw ParseError(msg.str());
    }
    lines.push_back(l);
  }
  std::vector<StampedPose> poses;
  for (const PoseLine& l : dropRepeatedLines(std::move(lines), file)) {
    const auto& v = l.values;
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    poses.push_back({v[0], poseFromTranslationQuaternion({v[1], v[2], v[3]}, q)});
  }
  return poses;
}

std::vector<Pose> posesForFrames(const fs::path& file, const std::vector<FrameFiles>& frames,
                                 double max_dt) {
  const std::vector<StampedPose> trajectory = readTumTrajectory(file);
  if (trajectory.empty()) throw DataError(where(file) + ": empty trajectory (no poses)");
  std::vector<Pose> poses;
  for (const FrameFiles& f : frames) {
    const long k = nearestPoseIndex(trajectory, f.timestamp, max_dt);
    if (k < 0) {
      std::ostringstream msg;
      msg << std::fixed << std::setprecision(6) << where(file) << ": no pose within " << max_dt
          << " s of frame " << f.name << " (timestamp " << f.timestamp
          << "), the first frame the trajectory does not cover; its " << trajectory.size()
          << " poses span " << trajectory.front().timestamp << " to " << trajectory.back().timestamp
          << " s";
      throw DataError(msg.str());
    }
    poses.push_back(trajectory[static_cast<std::size_t>(k)].T_world_cam);
  }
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
  const double orthogonality =
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-9) ||
      orthogonality > kRotationTolerance || R.determinant() < 0.0) {
    throw ParseError(
        where(file, lines[0].number) +
        ": not a rigid transform (rotation block not orthonormal or last row not 0 0 0 1)");
  }
  // Re-orthonormalise the rotation, which text files store to a few digits only.
  return poseFromTranslationQuaternion(m.topRightCorner<3, 1>(), Eigen::Quaterniond(R));
}

long nearestPoseIndex(const std::vector<StampedPose>& poses, double t, double max_dt) {
  auto it = std::lower_bound(poses.begin(), poses.end(), t, [](const StampedPose& p, double value) {
    return p.timestamp < value;
  });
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
