// The stand-in for the generated viewer assets, for a build without npm.
#ifndef QMP_VIEWER_ASSETS
#include "qmp/view/assets.h"

namespace qmp::view {

bool viewerAvailable() { return false; }
std::string viewerPageTemplate() { return {}; }
std::string viewerScript() { return {}; }

}  // namespace qmp::view
#endif
