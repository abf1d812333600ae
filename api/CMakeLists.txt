# The facade behind include/ergc: the pipeline, written once. Every module is
# linked privately: a consumer sees the public headers and ergc::core's types.
add_library(ergc_api
  compare.cpp
  decode.cpp
  encode.cpp
  files.cpp
  graph_pipeline.cpp
  reeb_graph.cpp
  sketch_file.cpp
)
add_library(ergc::api ALIAS ergc_api)
target_link_libraries(ergc_api PUBLIC ergc::core
                      PRIVATE ergc::erg ergc::encoder ergc::container ergc::decoder ergc::compare
                              ergc::formats ergc::graph_export ergc::repair)
