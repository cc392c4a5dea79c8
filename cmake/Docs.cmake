# Doxygen HTML of the public headers (include/qmp): `cmake --build build
# --target qmp_docs` writes build/docs/html/index.html. Needs Debian's
# doxygen; without it there is no such target.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "qmp")
  set(DOXYGEN_PROJECT_NUMBER "${PROJECT_VERSION}")
  set(DOXYGEN_PROJECT_BRIEF "The Quotient-space roadMap Planner: library, Python module and CLI")
  set(DOXYGEN_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/docs")
  set(DOXYGEN_STRIP_FROM_INC_PATH "${PROJECT_SOURCE_DIR}/include")
  set(DOXYGEN_STRIP_FROM_PATH "${PROJECT_SOURCE_DIR}/include")
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  set(DOXYGEN_FILE_PATTERNS "*.h")
  set(DOXYGEN_RECURSIVE YES)
  doxygen_add_docs(qmp_docs "${PROJECT_SOURCE_DIR}/include/qmp"
                   COMMENT "Doxygen HTML of the public headers in ${PROJECT_BINARY_DIR}/docs/html")
else()
  message(STATUS "qmp: doxygen not found, no qmp_docs target")
endif()
