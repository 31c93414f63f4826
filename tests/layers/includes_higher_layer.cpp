// Compiled against the mapping layer's include folder: passages is above mapping, so the build
// must refuse this include (docs/architecture.md, "Layers").
#include "lintel/passages/passage_options.hpp"
