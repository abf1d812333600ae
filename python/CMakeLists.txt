# The Python module `ergc` over the public API (pybind11), built only when
# Debian's pybind11 and Python headers are found.

# Debian's interpreter by default: python3-numpy and python3-pytest install
# into it, while the python3 first on PATH may be another one (pyenv).
# Either spelling overrides it on the command line.
if(NOT DEFINED Python_EXECUTABLE)
  if(DEFINED PYTHON_EXECUTABLE)
    set(ergc_python_default "${PYTHON_EXECUTABLE}")
  else()
    set(ergc_python_default /usr/bin/python3)
  endif()
  set(Python_EXECUTABLE "${ergc_python_default}"
      CACHE FILEPATH "The Python the ergc module is built and tested for")
endif()
set(PYTHON_EXECUTABLE "${Python_EXECUTABLE}")

# Found here rather than by pybind11, whose own search is REQUIRED: without
# the headers the module is skipped, not the whole build.
find_package(Python 3.6 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "ergc: Python module not built (needs pybind11-dev and python3-dev for "
                 "${Python_EXECUTABLE})")
  return()
endif()

# NO_EXTRAS: no link-time optimization, which would only cover these few
# files (the libraries are not built for it) and warns about serial jobs.
pybind11_add_module(ergc_python NO_EXTRAS
  arrays.cpp
  arguments.cpp
  errors.cpp
  module.cpp
  results.cpp
)
# The module imports as `ergc`; the target name `ergc` is the command line tool.
# One unity file: pybind11's headers are parsed once rather than five times.
set_target_properties(ergc_python PROPERTIES OUTPUT_NAME ergc LIBRARY_OUTPUT_DIRECTORY
                                                              ${CMAKE_CURRENT_BINARY_DIR}
                                             UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_link_libraries(ergc_python PRIVATE ergc::api)

if(ERGC_BUILD_TESTS)
  # Building the test suite builds the module its ctest test imports.
  add_dependencies(ergc_tests ergc_python)
  add_test(NAME python_module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                      python/tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:ergc_python>;ERGC_BINARY=$<TARGET_FILE:ergc>"
    TIMEOUT 600)
endif()
