# Mesh file I/O. tinygltf is compiled privately inside gltf_io.cpp under a
# renamed namespace: Debian's libdraco exports its own older tinygltf, and
# linking TinyGLTF::TinyGLTF next to it crashes.
add_library(ergc_formats
  compact_glb.cpp
  gltf_io.cpp
  gzip_input.cpp
  json_nesting.cpp
  mesh_io.cpp
  mesh_writers.cpp
  meshopt_buffers.cpp
  obj_reader.cpp
  off_reader.cpp
  ply_reader.cpp
  polygon_triangulation.cpp
  stl_reader.cpp
  vertex_welding.cpp
)
add_library(ergc::formats ALIAS ergc_formats)
target_link_libraries(ergc_formats PUBLIC ergc::core PRIVATE ZLIB::ZLIB nlohmann_json::nlohmann_json CGAL::CGAL
                      meshoptimizer::meshoptimizer)

# GLB with KHR_draco_mesh_compression for `ergc decode --draco`: Draco only,
# never tinygltf, in this translation unit; with it the GLB container and the
# ERGC_sketch embedding that compact_glb.cpp uses too.
add_library(ergc_draco_glb STATIC draco_glb.cpp glb_container.cpp sketch_glb.cpp)
target_link_libraries(ergc_draco_glb PUBLIC ergc::core PRIVATE draco::draco nlohmann_json::nlohmann_json)
target_link_libraries(ergc_formats PRIVATE ergc_draco_glb)
ergc_fuzz_coverage(ergc_formats)
ergc_fuzz_coverage(ergc_draco_glb)
