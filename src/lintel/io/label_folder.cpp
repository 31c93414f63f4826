#include "lintel/io/label_folder.hpp"

#include "lintel/io/atomic_write.hpp"
#include "lintel/io/class_map.hpp"
#include "lintel/io/image_io.hpp"

namespace lintel::io {

LabelFolderWriter::LabelFolderWriter(std::filesystem::path dir) : dir_(std::move(dir)) {
  createDirectories(dir_);
  writeIdentityClassMap(dir_ / "class_map.yaml");
}

void LabelFolderWriter::write(const Frame& frame) {
  writePng(dir_ / (frame.name + ".png"), frame.labels);
  names_.push_back(frame.name);
}

void LabelFolderWriter::finish() const {
  std::string list =
      "# frames labelled by the segmenter (the keyframes of `lintel map --save-labels`)\n";
  for (const auto& name : names_) list += name + "\n";
  writeTextAtomically(dir_ / kKeyframeListFile, list);
}

}  // namespace lintel::io
