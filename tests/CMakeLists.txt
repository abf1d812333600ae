find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ergc_tests
  helpers.cpp
  cli_test.cpp
  corpus_test.cpp
  erg_test.cpp
  manifest.cpp
  topology_test.cpp
)
target_link_libraries(ergc_tests PRIVATE ergc::core ergc::erg ergc::formats GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(ergc_tests PRIVATE
  ERGC_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes"
  ERGC_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  ERGC_BINARY="$<TARGET_FILE:ergc>")
add_dependencies(ergc_tests ergc)
gtest_discover_tests(ergc_tests DISCOVERY_TIMEOUT 60)
