#pragma once
// Where produced frames go: the simulator renders into a FrameSink and does not know the format
// on disk (io::TumFolderWriter writes the TUM RGB-D layout; a test can keep frames in memory).
#include "lintel/core/frame.hpp"

namespace lintel::io {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Stores one frame (rgb, depth in metres, labels and instances when not empty, its pose when
  /// set). May be called from several threads at once and in any order of frame.index.
  virtual void write(const Frame& frame) = 0;
  /// Called once after the last frame: writes whatever lists the frames.
  virtual void finish() = 0;
};

}  // namespace lintel::io
