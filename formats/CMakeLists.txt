# Mesh file I/O. tinygltf is compiled privately inside gltf_io.cpp under a
# renamed namespace: Debian's libdraco exports its own older tinygltf, and
# linking TinyGLTF::TinyGLTF next to it crashes.
add_library(ergc_formats
  atomic_file.cpp
  erg_codec.cpp
  erg_entropy.cpp
  erg_implied_arcs.cpp
  erg_point_prediction.cpp
  gltf_io.cpp
  graph_export.cpp
  graph_glb.cpp
  gzip_input.cpp
  huge_pages.cpp
  json_nesting.cpp
  mesh_io.cpp
  mesh_writers.cpp
  obj_reader.cpp
  off_reader.cpp
  ply_reader.cpp
  polygon_triangulation.cpp
  stl_reader.cpp
  vertex_welding.cpp
)
add_library(ergc::formats ALIAS ergc_formats)
target_link_libraries(ergc_formats PUBLIC ergc::core ergc::erg nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB nlohmann_json::nlohmann_json CGAL::CGAL)

# The .erg codec's Draco point stream: Draco is seen by erg_draco.cpp only and
# linked privately (its tinygltf symbols must never meet tinygltf's headers).
add_library(ergc_erg_draco STATIC erg_draco.cpp)
target_link_libraries(ergc_erg_draco PRIVATE ergc_options draco::draco)
target_link_libraries(ergc_formats PRIVATE ergc_erg_draco)

# GLB with KHR_draco_mesh_compression for `ergc decode --draco`: Draco only,
# never tinygltf, in this translation unit.
add_library(ergc_draco_glb STATIC draco_glb.cpp)
target_link_libraries(ergc_draco_glb PUBLIC ergc::core PRIVATE draco::draco nlohmann_json::nlohmann_json)
target_link_libraries(ergc_formats PRIVATE ergc_draco_glb)
