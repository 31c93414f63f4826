#pragma once
// A folder of label images that a segmenter made (`lintel map --save-labels DIR`), in the
// dataset label format (docs/datasets.md), so that a later `lintel map --labels DIR` (or the
// folder as a dataset's semantic/) reads them instead of running the model again:
//   <frame name>.png   8-bit, Lintel's label values (one per keyframe)
//   class_map.yaml     Lintel's identity class map
//   keyframes.txt      the frames labelled, one name a line
// Only keyframes are segmented, so the folder lacks the other frames' images: keyframes.txt
// tells the dataset reader that this is expected, not a missing file.
#include <filesystem>
#include <string>
#include <vector>

#include "lintel/core/frame.hpp"

namespace lintel::io {

/// The file that marks a label folder as holding keyframes only.
inline constexpr const char* kKeyframeListFile = "keyframes.txt";

class LabelFolderWriter {
 public:
  /// Creates `dir` (IoError naming it when it cannot) and writes its class map.
  explicit LabelFolderWriter(std::filesystem::path dir);
  /// Writes `frame.labels` as <frame.name>.png.
  void write(const Frame& frame);
  /// Writes keyframes.txt, the list of frames written.
  void finish() const;

 private:
  std::filesystem::path dir_;
  std::vector<std::string> names_;
};

}  // namespace lintel::io
