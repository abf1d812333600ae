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
target_link_libraries(ergc PRIVATE ergc::core ergc::erg ergc::encoder ergc::formats CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_link_libraries(ergc PRIVATE ergc::decoder ergc::compare)
target_link_libraries(ergc PRIVATE ergc::repair)
set_target_properties(ergc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
