# Sketch <-> .erg bytes (docs/FORMAT.md). Depends on core only, so the fuzz
# targets and the WebAssembly decoder link it alone.
add_library(ergc_container
  chunks.cpp
  container.cpp
  contour_section.cpp
  entropy_coder.cpp
  framing.cpp
  graph_section.cpp
  grid_snap.cpp
  header_section.cpp
  implied_arcs.cpp
  point_prediction.cpp
  sketch_check.cpp
)
add_library(ergc::container ALIAS ergc_container)
target_link_libraries(ergc_container PUBLIC ergc::core)
# zlib's crc32 for the section checksums (container/framing.cpp).
target_link_libraries(ergc_container PRIVATE ZLIB::ZLIB)

# The Draco point stream: Draco is seen by draco_points.cpp only and linked
# privately (its tinygltf symbols must never meet tinygltf's headers).
add_library(ergc_draco_points STATIC draco_points.cpp)
target_link_libraries(ergc_draco_points PRIVATE ergc_options draco::draco)
target_link_libraries(ergc_container PRIVATE ergc_draco_points)
ergc_fuzz_coverage(ergc_container)
ergc_fuzz_coverage(ergc_draco_points)
