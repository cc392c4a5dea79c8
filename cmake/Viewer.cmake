# The browser viewer of `qmp view`: three.js from the npm registry,
# bundled with viewer/src by esbuild and compiled into qmp as string
# literals, so that qmp writes pages that open offline.
#
# Include after the qmp_view target (the library of include/qmp/view), which
# the assets are compiled into. Without Node.js and npm (or with
# -DQMP_VIEWER=OFF) qmp builds without the viewer, with
# src/view/assets_missing.cpp, and writing a page says why it cannot draw.
option(QMP_VIEWER "Build the browser viewer of 'qmp view' (needs Node.js and npm)" ON)

set(QMP_VIEWER_ENABLED OFF)
if(QMP_VIEWER)
  find_program(QMP_NODE node)
  find_program(QMP_NPM npm)
  if(QMP_NODE AND QMP_NPM)
    set(QMP_VIEWER_ENABLED ON)
  else()
    message(STATUS "qmp viewer: disabled, Node.js and npm not found (qmp view will say so)")
  endif()
endif()

if(QMP_VIEWER_ENABLED)
  set(viewer_src ${PROJECT_SOURCE_DIR}/viewer)
  # The packages go to the build folder, not the source tree, so that every
  # build (Release, ASan) has its own, pinned by viewer/package-lock.json.
  set(QMP_VIEWER_NPM_DIR ${PROJECT_BINARY_DIR}/viewer-npm)
  set(QMP_VIEWER_NODE_MODULES ${QMP_VIEWER_NPM_DIR}/node_modules)
  set(stamp ${QMP_VIEWER_NODE_MODULES}/.qmp-installed)
  file(MAKE_DIRECTORY ${QMP_VIEWER_NPM_DIR})
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -E copy ${viewer_src}/package.json ${viewer_src}/package-lock.json
            ${QMP_VIEWER_NPM_DIR}
    COMMAND ${QMP_NPM} ci --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    WORKING_DIRECTORY ${QMP_VIEWER_NPM_DIR}
    DEPENDS ${viewer_src}/package.json ${viewer_src}/package-lock.json
    COMMENT "Installing the viewer's npm packages (three.js, esbuild, playwright-core)"
    VERBATIM)
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${viewer_src}/src/*)
  set(QMP_VIEWER_ASSETS_CPP ${PROJECT_BINARY_DIR}/viewer-assets/view_assets.cpp)
  add_custom_command(
    OUTPUT ${QMP_VIEWER_ASSETS_CPP}
    COMMAND ${QMP_NODE} ${viewer_src}/tools/build.mjs --node-modules ${QMP_VIEWER_NODE_MODULES}
            --out ${QMP_VIEWER_ASSETS_CPP}
    DEPENDS ${stamp} ${viewer_src}/tools/build.mjs ${viewer_sources}
    COMMENT "Bundling the viewer (three.js and viewer/src) into qmp"
    VERBATIM)
  target_sources(qmp_view PRIVATE ${QMP_VIEWER_ASSETS_CPP})
  target_compile_definitions(qmp_view PRIVATE QMP_VIEWER_ASSETS=1)
endif()
