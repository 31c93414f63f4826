// Compiled against the tracking layer's include folder: tracking uses core only (USES in
// src/CMakeLists.txt), so io, although below it, must be refused (docs/architecture.md).
#include "lintel/io/frame_source.hpp"
