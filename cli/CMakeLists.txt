# The ergc verbs: parse, call the public API (include/ergc), report.
add_executable(ergc
  batch_encode.cpp batch_inputs.cpp progress.cpp
  command_support.cpp
  compare_command.cpp
  decode_command.cpp
  encode_command.cpp
  graph_command.cpp
  graph_input.cpp
  huge_pages.cpp
  info_command.cpp
  main.cpp
  repair_command.cpp
)
target_link_libraries(ergc PRIVATE ergc::api CLI11::CLI11 nlohmann_json::nlohmann_json)
# Eight files at a time, so CLI11's and the API's headers are parsed once per
# batch: 130 -> 62 s of CPU per build.
set_target_properties(ergc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
                                      UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
if(ERGC_INSTALL)
  install(TARGETS ergc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
