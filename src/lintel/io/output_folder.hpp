#pragma once
// A folder of outputs that changes as a whole: everything is written into a staging folder
// beside it, and commit() swaps the staging folder in with one atomic rename (Linux
// renameat2 RENAME_EXCHANGE), so the folder always holds either the previous complete set of
// outputs or the new complete set, never a mix of two runs (docs/datasets.md, "Outputs").
#include <filesystem>
#include <functional>
#include <string>

namespace lintel::io {

class OutputFolder {
 public:
  /// Prepares to replace `dir`. The staging folder is created now, so an unwritable place is an
  /// IoError before any work is done. An existing `dir` that is not empty must hold `marker`, a
  /// file the same kind of output writes (report.json for a map), unless `replace_any`; with an
  /// empty `marker` every non-empty folder needs `replace_any`. An IoError says so otherwise:
  /// a folder that may be somebody else's is never replaced unasked.
  OutputFolder(std::filesystem::path dir, const std::string& marker, bool replace_any = false);
  /// Removes the staging folder unless committed (the previous outputs stay untouched).
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Where the outputs are written before commit().
  const std::filesystem::path& staging() const { return staging_; }
  /// Runs `write` on the staging folder; an IoError it throws names the destination instead
  /// (a user knows the folder they asked for, not the staging folder beside it).
  void write(const std::function<void(const std::filesystem::path& staging)>& write) const;
  /// The folder the outputs will be in.
  const std::filesystem::path& destination() const { return dir_; }
  /// Swaps the staging folder in and removes the previous outputs.
  void commit();

 private:
  std::filesystem::path dir_, staging_;
  bool committed_ = false;
};

}  // namespace lintel::io
