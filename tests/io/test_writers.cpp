#include <sys/stat.h>

#include <fstream>
#include <thread>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/atomic_write.hpp"
#include "lintel/io/json_io.hpp"
#include "lintel/io/ply.hpp"
#include "lintel/io/trajectory.hpp"

namespace lintel::io {
namespace {
namespace fs = std::filesystem;

std::size_t filesIn(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicWrite, FailureKeepsTheOldFileAndLeavesNoTemporary) {
  test::TempDir dir;
  writeTextAtomically(dir / "out.txt", "old");
  EXPECT_THROW(writeFileAtomically(dir / "out.txt",
                                   [](std::ostream& out) {
                                     out << "half of the new";
                                     throw DataError("writer failed midway");
                                   }),
               DataError);
  std::ifstream in(dir / "out.txt");
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "old");
  EXPECT_EQ(filesIn(dir.path()), 1u);
}

TEST(AtomicWrite, UnwritableDestinationNamesTheFile) {
  test::TempDir dir;
  test::writeText(dir / "blocker", "a file where a folder should be");
  test::expectErrorMentions<IoError>([&] { writeTextAtomically(dir / "blocker" / "x.txt", "x"); },
                                     {"blocker"});
}

TEST(Ply, RoundTripsPointsColoursAndLabels) {
  test::TempDir dir;
  PointCloud cloud;
  cloud.points = {{0.f, 1.f, 2.f}, {-1.5f, 2.25f, 1e-3f}};
  cloud.colors = {{{255, 0, 10}}, {{1, 2, 3}}};
  cloud.labels = {4, 65535};
  writePly(dir / "c.ply", cloud);
  const PointCloud back = readPly(dir / "c.ply");
  ASSERT_EQ(back.points.size(), 2u);
  EXPECT_EQ(back.points[1], cloud.points[1]);
  EXPECT_EQ(back.colors[0], cloud.colors[0]);
  EXPECT_EQ(back.labels[1], 65535);
  // Header size + 2 records of 12 + 3 + 2 bytes.
  std::ifstream in(dir / "c.ply", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(all.size() - (all.find("end_header\n") + 11), 2u * 17u);
}

TEST(Trajectory, TumRoundTrip) {
  test::TempDir dir;
  const Pose T = poseFromTranslationQuaternion(
      {1.0, -2.0, 0.5},
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized())));
  writeTumTrajectory(dir / "t.txt", {{12.5, T}, {12.6, Pose::Identity()}});
  const auto back = readTumTrajectory(dir / "t.txt");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_NEAR(back[0].timestamp, 12.5, 1e-9);
  EXPECT_TRUE(back[0].T_world_cam.isApprox(T, 1e-6));
  EXPECT_EQ(nearestPoseIndex(back, 12.58, 0.02), 1);
  EXPECT_EQ(nearestPoseIndex(back, 12.53, 0.02), -1);
}

TEST(Json, RoundTripAndMalformedNamesLine) {
  test::TempDir dir;
  writeJson(dir / "a.json", nlohmann::json{{"format", "x"}, {"version", 1}});
  EXPECT_EQ(readJson(dir / "a.json")["version"], 1);
  test::writeText(dir / "b.json", "{\n  \"a\": 1,\n  \"b\": ]\n}\n");
  test::expectErrorMentions<ParseError>([&] { readJson(dir / "b.json"); },
                                        {"b.json:3", "malformed JSON"});
}

}  // namespace
}  // namespace lintel::io

namespace lintel::io {
namespace {

// Found by fuzz_ply (fuzz/, issue 17): "element vertepx 3999...9" (126 digits) made readPly
// resize its vectors to 2^64 - 1 (std::length_error, "internal error" for the user); a count
// that fits in 64 bits but not in the file would have allocated gigabytes before finding the
// file short.
TEST(PlyReader, ACountThatOverflowsOrOutrunsTheFileIsAParseErrorBeforeAnyAllocation) {
  const fs::path found = test::fixtureDir() / "fuzz" / "ply_vertex_count_overflow.ply";
  test::expectErrorMentions<ParseError>([&] { readPly(found); },
                                        {found.string() + ":3:", "element vertex N", "..."});
  test::TempDir dir;
  test::writeText(dir / "digits.ply", "ply\nformat binary_little_endian 1.0\nelement vertex " +
                                          std::string(40, '9') + "\nend_header\n");
  test::expectErrorMentions<ParseError>([&] { readPly(dir / "digits.ply"); },
                                        {"digits.ply:3:", "vertex count must be a whole number"});
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  test::writeText(dir / "big.ply", header + std::string(24, '\0'));  // two points, not 4e9
  test::expectErrorMentions<ParseError>([&] { readPly(dir / "big.ply"); },
                                        {"big.ply", "4000000000 points expected, 24 bytes"});
}

TEST(PlyReader, AHeaderOtherThanLintelsIsAParseErrorNamingTheLine) {
  test::TempDir dir;
  auto header = [](const std::string& middle) {
    return "ply\nformat binary_little_endian 1.0\nelement vertex 1\n" + middle + "end_header\n" +
           std::string(12, '\0');
  };
  test::writeText(dir / "double.ply", header("property double x\nproperty float y\nproperty float z\n"));
  test::expectErrorMentions<ParseError>([&] { readPly(dir / "double.ply"); },
                                        {"double.ply", "float x y z"});
  test::writeText(dir / "ascii.ply", "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n");
  test::expectErrorMentions<ParseError>([&] { readPly(dir / "ascii.ply"); },
                                        {"ascii.ply:2:", "binary little-endian"});
  test::writeText(dir / "face.ply", header("property float x\nproperty float y\nproperty float z\nelement face 1\n"));
  test::expectErrorMentions<ParseError>([&] { readPly(dir / "face.ply"); }, {"face.ply:7:", "element vertex"});
  test::writeText(dir / "endless.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 0\n");
  test::expectErrorMentions<ParseError>([&] { readPly(dir / "endless.ply"); }, {"no end_header"});
  // Found by fuzz_ply after the first fix: a bare "property" line threw std::out_of_range.
  test::expectErrorMentions<ParseError>(
      [&] { readPly(test::fixtureDir() / "fuzz" / "ply_bare_property.ply"); }, {"ply_bare_property.ply:"});
  test::writeText(dir / "bare.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty\nend_header\n");
  test::expectErrorMentions<ParseError>([&] { readPly(dir / "bare.ply"); }, {"bare.ply:4:", "property TYPE NAME"});
  test::writeText(dir / "esc.ply", "ply\nformat \x1b[31m\nend_header\n");
  test::expectErrorMentions<ParseError>([&] { readPly(dir / "esc.ply"); }, {"esc.ply:2:", "\\x1b[31m"});
  test::writeText(dir / "obj.ply", "v 1 2 3\n");
  test::expectErrorMentions<ParseError>([&] { readPly(dir / "obj.ply"); }, {"obj.ply:1:", "not a PLY file"});
}

// Every shape writePly writes reads back: with and without colours and labels, none or three
// points; and from a pipe, which has no size to check the count against.
TEST(PlyReader, EveryShapeLintelWritesReadsBackAlsoFromAPipe) {
  test::TempDir dir;
  for (const bool colours : {false, true}) {
    for (const bool labels : {false, true}) {
      for (const int n : {0, 3}) {
        PointCloud cloud;
        for (int i = 0; i < n; ++i) {
          cloud.points.emplace_back(static_cast<float>(i), 1.5f, -2.f);
          if (colours) cloud.colors.push_back({static_cast<std::uint8_t>(i), 2, 3});
          if (labels) cloud.labels.push_back(static_cast<std::uint16_t>(100 + i));
        }
        writePly(dir / "c.ply", cloud);
        const PointCloud back = readPly(dir / "c.ply");
        EXPECT_EQ(back.points, cloud.points) << colours << labels << n;
        EXPECT_EQ(back.colors, cloud.colors) << colours << labels << n;
        EXPECT_EQ(back.labels, cloud.labels) << colours << labels << n;
      }
    }
  }
  const fs::path fifo = dir / "pipe.ply";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] {
    std::ofstream(fifo, std::ios::binary) << test::readFile(dir / "c.ply");  // 3 points, both
  });
  const PointCloud piped = readPly(fifo);
  writer.join();
  EXPECT_EQ(piped.points.size(), 3u);
  EXPECT_EQ(piped.labels.size(), 3u);
}

}  // namespace
}  // namespace lintel::io
