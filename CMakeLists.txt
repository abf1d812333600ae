cmake_minimum_required(VERSION 3.22)
project(ergc VERSION 0.4.0 DESCRIPTION "Extended Reeb graph shape sketches" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(ergc_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ergc_top_level ON)
endif()
option(ERGC_BUILD_TESTS "Build the GoogleTest suite" ${ergc_top_level})
option(ERGC_BUILD_BENCH "Build the benchmarks" ${ergc_top_level})
option(ERGC_BUILD_PYTHON "Build the Python module (needs pybind11)" ${ergc_top_level})
option(ERGC_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(ERGC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ERGC_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ERGC_INSTALL "Generate the install rules (library, headers, package config, ergc)"
       ${ergc_top_level})
option(ERGC_WEB "Build only the WebAssembly decoder (web/); configure with emcmake" OFF)

include(GNUInstallDirs)
# The modules are static libraries linked into libergc.so (api/) as well as
# into the ergc program, so their code is position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Flags every ergc target shares, carried by an interface target rather than
# global variables.
add_library(ergc_options INTERFACE)
target_compile_options(ergc_options INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${ERGC_WARNINGS_AS_ERRORS}>:-Werror>)
configure_file(include/ergc/version.h.in ${PROJECT_BINARY_DIR}/include/ergc/version.h @ONLY)
target_include_directories(ergc_options INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include
                           ${PROJECT_BINARY_DIR}/include)
if(ERGC_FUZZ)
  target_link_options(ergc_options INTERFACE -fsanitize=address,undefined)
endif()
# Coverage for libFuzzer in `target`, one of the libraries the targets in
# fuzz/ reach (the readers); the targets add the fuzzer's main. Only those
# are instrumented, so one sanitized build (ERGC_SANITIZE with ERGC_FUZZ,
# scripts/test-sanitized.sh) holds the tests and the fuzz targets without
# slowing the decoder's tests by the coverage callbacks.
function(ergc_fuzz_coverage target)
  if(ERGC_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                           -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  endif()
endfunction()
if(ERGC_SANITIZE)
  target_compile_options(ergc_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(ergc_options INTERFACE -fsanitize=address,undefined)
endif()

if(ERGC_WEB)
  # The decoder alone, for emscripten: core, container and decoder from their
  # own lists, with stand-ins for the native packages (web/CMakeLists.txt).
  add_subdirectory(web)
  return()
endif()

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)  # Debian's config has no version file
find_package(CGAL CONFIG REQUIRED)
find_package(draco CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)  # EXT_meshopt_compression input
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(ergc_options INTERFACE Threads::Threads)  # batch encode, compare

add_subdirectory(core)
add_subdirectory(erg)
add_subdirectory(encoder)
add_subdirectory(decoder)
add_subdirectory(compare)
add_subdirectory(repair)
add_subdirectory(formats)
add_subdirectory(container)
add_subdirectory(graph_export)
add_subdirectory(api)
add_subdirectory(cli)

if(ERGC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ERGC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ERGC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ERGC_FUZZ)
  add_subdirectory(fuzz)
endif()
