#pragma once
#include <string_view>

namespace lintel::cli {

/// The viewer's page template (viewer/, bundled at build time), or empty when this lintel was
/// built without node (apps/CMakeLists.txt, LINTEL_BUILD_VIEWER).
std::string_view viewerPageTemplate();

}  // namespace lintel::cli
