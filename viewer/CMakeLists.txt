# Browser tests of the viewer: pages written by `qmp view`, opened
# in Debian's headless chromium through playwright-core. The test skips
# (exit 77) where /usr/bin/chromium is not installed.
if(NOT QMP_VIEWER_ENABLED)
  message(STATUS "qmp viewer: no browser tests (the viewer is disabled)")
  return()
endif()

add_test(NAME viewer_browser_tests
  COMMAND ${QMP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/test/viewer.test.mjs
          --qmp $<TARGET_FILE:qmp_cli>
          --node-modules ${QMP_VIEWER_NODE_MODULES}
          --source ${PROJECT_SOURCE_DIR}
          --shared ${PROJECT_SOURCE_DIR}/../shared
          --work ${CMAKE_CURRENT_BINARY_DIR}/test-output)
set_tests_properties(viewer_browser_tests PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS viewer RUN_SERIAL TRUE)
