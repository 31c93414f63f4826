#include <fstream>

#include <gtest/gtest.h>

#include "../test_util.hpp"
#include "lintel/core/error.hpp"
#include "lintel/io/output_folder.hpp"

namespace lintel::io {
namespace {
namespace fs = std::filesystem;
using test::TempDir;
using test::writeText;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

TEST(OutputFolder, NewFolderAppearsWholeOnCommit) {
  TempDir dir;
  const fs::path out = dir / "map";
  {
    OutputFolder folder(out, "report.json");
    EXPECT_FALSE(fs::exists(out));  // nothing at the destination until commit
    writeText(folder.staging() / "scene_graph.json", "new");
    writeText(folder.staging() / "report.json", "new");
    folder.commit();
  }
  EXPECT_EQ(readText(out / "scene_graph.json"), "new");
  EXPECT_EQ(entries(dir.path()), 1u);  // the staging folder is gone
}

TEST(OutputFolder, EarlierRunIsReplacedAsAWholeAndKeptWhenTheRunFails) {
  TempDir dir;
  const fs::path out = dir / "map";
  writeText(out / "scene_graph.json", "old");
  writeText(out / "walls.ply", "old");
  writeText(out / "report.json", "old");
  try {
    OutputFolder folder(out, "report.json");
    writeText(folder.staging() / "scene_graph.json", "new");
    throw DataError("the mapping failed half-way");
  } catch (const DataError&) {
  }
  EXPECT_EQ(readText(out / "scene_graph.json"), "old");  // untouched: all old
  EXPECT_EQ(entries(dir.path()), 1u);
  {
    OutputFolder folder(out, "report.json");
    writeText(folder.staging() / "scene_graph.json", "new");
    writeText(folder.staging() / "report.json", "new");
    folder.commit();
  }
  EXPECT_EQ(readText(out / "scene_graph.json"), "new");  // all new: no walls.ply of the old run
  EXPECT_FALSE(fs::exists(out / "walls.ply"));
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(OutputFolder, ForeignOrNonEmptyFoldersNeedForce) {
  TempDir dir;
  writeText(dir / "photos" / "cat.png", "precious");
  test::expectErrorMentions<IoError>([&] { OutputFolder f(dir / "photos", "report.json"); },
                                     {"photos", "not empty", "report.json", "--force"});
  writeText(dir / "sim" / "ground_truth.json", "{}");
  test::expectErrorMentions<IoError>([&] { OutputFolder f(dir / "sim", ""); },
                                     {"sim", "not empty", "--force"});
  fs::create_directories(dir / "empty");
  EXPECT_NO_THROW(OutputFolder(dir / "empty", ""));
  OutputFolder forced(dir / "photos", "report.json", /*replace_any=*/true);
  forced.commit();
  EXPECT_FALSE(fs::exists(dir / "photos" / "cat.png"));
}

TEST(OutputFolder, UnwritablePlaceIsFoundBeforeAnyWork) {
  TempDir dir;
  writeText(dir / "file", "a file, not a folder");
  test::expectErrorMentions<IoError>([&] { OutputFolder f(dir / "file" / "map", "report.json"); },
                                     {"file"});
  test::expectErrorMentions<IoError>([&] { OutputFolder f(dir / "file", "report.json"); },
                                     {"not a folder"});
}

// A write that fails inside the staging folder is reported at the folder the user asked for:
// the staging folder is an implementation detail (and is gone by the time the user looks).
TEST(OutputFolder, AWriteErrorNamesTheDestinationNotTheStagingFolder) {
  TempDir dir;
  const fs::path out = dir / "map";
  OutputFolder folder(out, "report.json");
  try {
    folder.write([](const fs::path& staging) {
      throw IoError((staging / "scene_graph.json").string() + ": write failed (No space left)");
    });
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              (fs::absolute(out).lexically_normal() / "scene_graph.json").string() +
                  ": write failed (No space left)");
  }
  // Errors of other kinds pass unchanged.
  EXPECT_THROW(folder.write([](const fs::path&) { throw DataError("bad"); }), DataError);
}

TEST(OutputFolder, StagingOfADeadRunIsRemoved) {
  TempDir dir;
  // PID 2^22 + 1 is above Linux's pid_max limit, so no process has it.
  const fs::path stale = dir / ".map.lintel-staging.4194305";
  writeText(stale / "scene_graph.json", "half");
  OutputFolder folder(dir / "map", "report.json");
  EXPECT_FALSE(fs::exists(stale));
}

}  // namespace
}  // namespace lintel::io
