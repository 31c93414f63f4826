// Compiled against the mapping layer's include folder: perception is below mapping, so this
// must compile (the twin of includes_higher_layer.cpp, which must not).
#include "lintel/perception/perception_options.hpp"
