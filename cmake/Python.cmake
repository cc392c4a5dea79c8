# The Python module `qmp` (python/), built with pybind11 for the system
# Python (Debian: python3-dev, python3-pybind11; the tests need
# python3-pytest and python3-numpy). /usr/bin/python3 is preferred over a
# python3 found first on PATH, which may lack those packages; give
# -DPython3_EXECUTABLE=... for another one.
#
# Include after the layer libraries. Off by default in sanitizer builds: a
# sanitized module loads only with the sanitizer runtime preloaded into Python.
if(QMP_SANITIZE)
  set(qmp_python_default OFF)
else()
  set(qmp_python_default ON)
endif()
option(QMP_PYTHON "Build the Python module qmp (needs pybind11 and the Python headers)"
       ${qmp_python_default})

set(QMP_PYTHON_ENABLED OFF)
if(QMP_PYTHON)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python that the qmp module is for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    # pybind11 takes the Python3 found above (its FindPython mode).
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(QMP_PYTHON_ENABLED ON)
  else()
    message(STATUS "qmp Python module: disabled (pybind11 or the Python headers not found)")
  endif()
endif()

if(QMP_PYTHON_ENABLED)
  file(GLOB qmp_python_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/*.cpp)
  # NO_EXTRAS: no link-time optimisation (its serial LTRANS warnings).
  pybind11_add_module(qmp_python NO_EXTRAS ${qmp_python_srcs})
  set_target_properties(qmp_python PROPERTIES OUTPUT_NAME qmp
                                              LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  target_link_libraries(qmp_python PRIVATE qmp)
  set(QMP_PYTHON_INSTALL_DIR lib/python3/dist-packages
      CACHE STRING "Where the Python module is installed, relative to the prefix")
  install(TARGETS qmp_python LIBRARY DESTINATION ${QMP_PYTHON_INSTALL_DIR})

  if(QMP_BUILD_TESTS)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy"
                    RESULT_VARIABLE qmp_pytest_missing OUTPUT_QUIET ERROR_QUIET)
    if(qmp_pytest_missing)
      message(STATUS "qmp Python tests: not registered (pytest or numpy missing for "
                     "${Python3_EXECUTABLE})")
    else()
      add_test(NAME python_tests
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                       ${PROJECT_SOURCE_DIR}/python/tests
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(python_tests PROPERTIES
                           ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
                           LABELS python)
    endif()
  endif()
endif()
