add_library(ergc_core
  atomic_file.cpp
  connectivity.cpp
  graph_counts.cpp
  huge_pages.cpp
  memory.cpp
  mesh.cpp
  node_type.cpp
  octahedral.cpp
  orientation.cpp
  position_grid.cpp
  quantization_grid.cpp
  sketch_validation.cpp
  topology.cpp
  vertex_normals.cpp
)
add_library(ergc::core ALIAS ergc_core)
target_link_libraries(ergc_core PUBLIC ergc_options)
ergc_fuzz_coverage(ergc_core)
