add_executable(ergc
  command_support.cpp
  graph_command.cpp
  huge_pages.cpp
  info_command.cpp
  main.cpp
)
target_link_libraries(ergc PRIVATE ergc::core ergc::erg ergc::formats CLI11::CLI11
                      nlohmann_json::nlohmann_json)
set_target_properties(ergc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
