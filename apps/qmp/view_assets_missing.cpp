// The stand-in for the generated viewer assets, for a build without npm.
#ifndef QMP_VIEWER_ASSETS
#include "view_assets.h"

namespace qmp::cli {

bool viewerAvailable() { return false; }
std::string viewerPageTemplate() { return {}; }
std::string viewerScript() { return {}; }

}  // namespace qmp::cli
#endif
