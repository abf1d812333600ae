# The facade behind include/ergc: the pipeline, written once. Every module is
# linked privately: a consumer sees the public headers and ergc::core's types.
set(ergc_api_sources
  compare.cpp
  decode.cpp
  decode_decimation.cpp
  embedded_sketch.cpp
  encode.cpp
  files.cpp
  graph_pipeline.cpp
  json_reports.cpp
  mesh_io.cpp
  reeb_graph.cpp
  sketch_geometry.cpp
  version.cpp
)
set(ergc_modules ergc::erg ergc::encoder ergc::container ergc::decoder ergc::decimation ergc::compare
    ergc::formats ergc::graph_export ergc::repair)
# Static, for the ergc program, the tests and the benchmarks.
add_library(ergc_api ${ergc_api_sources})
add_library(ergc::api ALIAS ergc_api)
target_link_libraries(ergc_api PUBLIC ergc::core PRIVATE ${ergc_modules} nlohmann_json::nlohmann_json)

# libergc: the public API (include/ergc) as one shared library, the form a
# program or the Python module links. Every module is a static library linked
# in privately, so CGAL, Draco, meshoptimizer, tinygltf and zlib stay inside:
# a consumer's include path and link line hold ergc alone. The facade and
# ergc_core (where the public types' methods live) are compiled into it, so
# every public symbol is in it whether the facade uses it or not; the archives
# then supply only what the facade calls.
get_target_property(ergc_core_sources ergc_core SOURCES)
list(TRANSFORM ergc_core_sources PREPEND ${PROJECT_SOURCE_DIR}/core/)
add_library(ergc_shared SHARED ${ergc_api_sources} ${ergc_core_sources})
add_library(ergc::ergc ALIAS ergc_shared)
target_link_libraries(ergc_shared PRIVATE ergc_options ${ergc_modules} nlohmann_json::nlohmann_json)
# Only the public API is exported: everything compiled into the library is
# hidden unless include/ergc marks it ERGC_API (ergc/export.h, generated
# below and installed with the headers), and nothing the module archives
# bring in (erg, decoder, CGAL, Boost, tinygltf...) is exported at all. The
# static modules themselves keep their default flags: ergc_api, the program
# and the tests link them directly.
set_target_properties(ergc_shared PROPERTIES CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
target_link_options(ergc_shared PRIVATE LINKER:--exclude-libs,ALL)
include(GenerateExportHeader)
generate_export_header(ergc_shared BASE_NAME ergc EXPORT_MACRO_NAME ERGC_API
                       EXPORT_FILE_NAME ${PROJECT_BINARY_DIR}/include/ergc/export.h)
target_include_directories(ergc_shared INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(ergc_shared INTERFACE cxx_std_20)  # std::span in ergc/mesh.h
set_target_properties(ergc_shared PROPERTIES
  OUTPUT_NAME ergc EXPORT_NAME ergc VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

if(ERGC_INSTALL)
  include(CMakePackageConfigHelpers)
  install(TARGETS ergc_shared EXPORT ergcTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ergc ${PROJECT_BINARY_DIR}/include/ergc
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ergc)
  install(EXPORT ergcTargets NAMESPACE ergc:: DESTINATION ${config_dir})
  configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/ergcConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/ergcConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/ergcConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/ergcConfig.cmake ${PROJECT_BINARY_DIR}/ergcConfigVersion.cmake
          DESTINATION ${config_dir})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/ergc.pc.in ${PROJECT_BINARY_DIR}/ergc.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/ergc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
