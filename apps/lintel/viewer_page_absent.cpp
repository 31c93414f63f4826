// The viewer's page when this lintel was built without node: none (lintel view says so).
#include "viewer_page.hpp"

namespace lintel::cli {

std::string_view viewerPageTemplate() { return {}; }

}  // namespace lintel::cli
