/// @file
/// @brief The viewer's page template and script (three.js bundled with the
/// viewer's own code), compiled into qmp so that a page needs no network.
///
/// cmake/Viewer.cmake generates their definitions from viewer/ with npm and
/// Node.js at build time; without them, src/view/assets_missing.cpp supplies
/// empty ones and `qmp view` explains why it cannot draw.
#pragma once

#include <string>

namespace qmp::view {

/// False when qmp was built without the viewer's assets.
bool viewerAvailable();
/// The HTML page with the markers `@QMP_TITLE@`, `@QMP_DATA@` and `@QMP_SCRIPT@`.
std::string viewerPageTemplate();
/// The bundled, minified script (an IIFE), safe to inline in a <script> element.
std::string viewerScript();

}  // namespace qmp::view
