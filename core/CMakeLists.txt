add_library(ergc_core
  connectivity.cpp
  memory.cpp
  mesh.cpp
  orientation.cpp
  quantization_grid.cpp
  sketch_validation.cpp
  topology.cpp
)
add_library(ergc::core ALIAS ergc_core)
target_link_libraries(ergc_core PUBLIC ergc_options)
