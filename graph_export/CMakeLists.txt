# The ERG as JSON, Graphviz DOT or GLB (T* coloured by region).
add_library(ergc_graph_export
  graph_export.cpp
  graph_glb.cpp
)
add_library(ergc::graph_export ALIAS ergc_graph_export)
target_link_libraries(ergc_graph_export PUBLIC ergc::core ergc::erg nlohmann_json::nlohmann_json
                      PRIVATE ergc::formats)
