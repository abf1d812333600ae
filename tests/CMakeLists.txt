find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ergc_tests
  helpers.cpp
  batch_test.cpp
  cli_runner.cpp
  classification_test.cpp
  cli_test.cpp
  compare_test.cpp
  compact_glb_test.cpp
  containment_test.cpp
  container_test.cpp
  corpus_test.cpp
  encoder_test.cpp
  error_bounded_test.cpp
  progressive_test.cpp
  decoder_test.cpp
  decimation_test.cpp
  embedded_sketch_test.cpp
  entropy_coder_test.cpp
  erg_test.cpp
  formats_test.cpp
  invariants_test.cpp
  manifest.cpp
  mesh_test.cpp
  meshopt_buffers_test.cpp
  point_prediction_test.cpp
  refinement_test.cpp
  repair_test.cpp
  sketch_geometry_test.cpp
  topology_test.cpp
  # The decoder's units (decoder/), with the helpers they share.
  decoder_helpers.cpp
  band_choice_test.cpp
  blending_test.cpp
  box_index_test.cpp
  corridors_test.cpp
  fallback_patches_test.cpp
  lifted_patch_test.cpp
  loop_cuts_test.cpp
  patch_acceptance_test.cpp
  patch_crossing_test.cpp
  planar_patch_test.cpp
  rings_test.cpp
  split_patch_test.cpp
  surface_under_construction_test.cpp
  tiling_test.cpp
  topology_check_test.cpp
  untangle_test.cpp
)
target_link_libraries(ergc_tests PRIVATE ergc::core ergc::erg ergc::formats GTest::gtest_main
                      nlohmann_json::nlohmann_json)
# Compiled eight files at a time: gtest's and the modules' headers are then
# parsed once per batch, which halves the suite's compile time (294 -> 170 s
# of CPU), paid twice per CI run (Release and sanitized). Helpers the files
# share live in helpers.h and decoder_helpers.h, not in each file.
set_target_properties(ergc_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
target_compile_definitions(ergc_tests PRIVATE
  ERGC_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes"
  ERGC_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  ERGC_BINARY="$<TARGET_FILE:ergc>"
  $<$<BOOL:${ERGC_SANITIZE}>:ERGC_SANITIZED_BUILD>)
add_dependencies(ergc_tests ergc)
target_link_libraries(ergc_tests PRIVATE ergc::encoder ZLIB::ZLIB meshoptimizer::meshoptimizer)
target_link_libraries(ergc_tests PRIVATE ergc::decoder ergc::decimation ergc::encoder ergc::compare)
target_link_libraries(ergc_tests PRIVATE ergc::repair ergc::container ergc::graph_export ergc::api)
gtest_discover_tests(ergc_tests DISCOVERY_TIMEOUT 60)

# Every GLB ergc writes passes the Khronos glTF validator (npm gltf-validator).
# Not in the sanitized build: it checks the files, and the writers run under
# the sanitizers in the CompactGlb and EmbeddedSketch gtests, every variant.
if(NOT ERGC_SANITIZE)
  add_test(NAME gltf_validator
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator_test.sh $<TARGET_FILE:ergc>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(gltf_validator PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The WebAssembly decoder (web/) decodes as this build's ergc does, in node.
# scripts/build-web.sh builds it into <build>/web; without it the test skips.
set(ERGC_WEB_BUILD_DIR ${PROJECT_BINARY_DIR}/web CACHE PATH
    "Where scripts/build-web.sh built the WebAssembly decoder")
add_test(NAME web_decoder
         COMMAND bash ${PROJECT_SOURCE_DIR}/web/test/node_test.sh decode_test.mjs $<TARGET_FILE:ergc>
                 ${ERGC_WEB_BUILD_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(web_decoder PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# Every GLB variant ergc writes loads in three.js in headless chromium
# (tests/browser/). Not in the sanitized build, like the validator.
if(NOT ERGC_SANITIZE)
  find_program(ERGC_NODE node)
  if(ERGC_NODE)
    add_test(NAME browser_glb_three
             COMMAND ${ERGC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/glb_three_test.mjs
                     $<TARGET_FILE:ergc> ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME browser_glb_three COMMAND sh -c "echo 'SKIP: node is not installed'; exit 77")
  endif()
  set_tests_properties(browser_glb_three PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
  # The viewer (web/viewer/) in headless chromium: GLB input needs only
  # three.js; .erg input needs the WebAssembly decoder scripts/build-web.sh
  # builds into <build>/web, and skips without it.
  foreach(mode glb sketch)
    add_test(NAME viewer_${mode}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer_test.sh ${mode}
                     $<TARGET_FILE:ergc> ${ERGC_WEB_BUILD_DIR} ${PROJECT_SOURCE_DIR})
    set_tests_properties(viewer_${mode} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
  # The three.js plugin (web/ERGCLoaderPlugin.js): it also skips without the
  # web build.
  add_test(NAME web_loader_plugin
           COMMAND bash ${PROJECT_SOURCE_DIR}/web/test/node_test.sh loader_plugin_test.mjs
                   $<TARGET_FILE:ergc> ${ERGC_WEB_BUILD_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(web_loader_plugin PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# `cmake --install` into a fresh prefix, then a consumer project built with
# find_package(ergc) and with pkg-config, run on a bundled mesh.
if(ERGC_INSTALL)
  add_test(NAME install_and_consume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_and_consume PROPERTIES TIMEOUT 300)
endif()
