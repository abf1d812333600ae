# libFuzzer targets (configure with CXX=clang++ and -DERGC_FUZZ=ON). The
# codec's sources are compiled into the target itself so that libFuzzer's
# coverage instrumentation sees them.
set(ergc_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
set(ergc_fuzz_codec_sources
  erg_reader_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/core/mesh.cpp
  ${PROJECT_SOURCE_DIR}/core/quantization_grid.cpp
  ${PROJECT_SOURCE_DIR}/formats/erg_codec.cpp
  ${PROJECT_SOURCE_DIR}/formats/erg_entropy.cpp
  ${PROJECT_SOURCE_DIR}/formats/erg_implied_arcs.cpp
  ${PROJECT_SOURCE_DIR}/formats/erg_point_prediction.cpp
  ${PROJECT_SOURCE_DIR}/formats/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/formats/gzip_input.cpp
  ${PROJECT_SOURCE_DIR}/formats/huge_pages.cpp
)
# erg_reader_fuzz: the reader as shipped. erg_payload_fuzz: checksums ignored,
# so that mutations reach the section parsers instead of stopping at the CRC.
foreach(target erg_reader_fuzz erg_payload_fuzz)
  add_executable(${target} ${ergc_fuzz_codec_sources})
  target_compile_options(${target} PRIVATE ${ergc_fuzz_flags})
  target_link_options(${target} PRIVATE ${ergc_fuzz_flags})
  # Draco's point-stream TU is linked uninstrumented (Draco itself is not ours).
  target_link_libraries(${target} PRIVATE ergc_options ergc_erg_draco ZLIB::ZLIB)
endforeach()
target_compile_definitions(erg_payload_fuzz PRIVATE ERGC_FUZZ_SKIP_CRC)

# The mesh readers, instrumented once and shared by one target per format.
add_library(ergc_fuzz_mesh_readers OBJECT
  ${PROJECT_SOURCE_DIR}/core/mesh.cpp
  ${PROJECT_SOURCE_DIR}/formats/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/formats/gltf_io.cpp
  ${PROJECT_SOURCE_DIR}/formats/gzip_input.cpp
  ${PROJECT_SOURCE_DIR}/formats/huge_pages.cpp
  ${PROJECT_SOURCE_DIR}/formats/json_nesting.cpp
  ${PROJECT_SOURCE_DIR}/formats/mesh_io.cpp
  ${PROJECT_SOURCE_DIR}/formats/mesh_writers.cpp
  ${PROJECT_SOURCE_DIR}/formats/obj_reader.cpp
  ${PROJECT_SOURCE_DIR}/formats/off_reader.cpp
  ${PROJECT_SOURCE_DIR}/formats/ply_reader.cpp
  ${PROJECT_SOURCE_DIR}/formats/polygon_triangulation.cpp
  ${PROJECT_SOURCE_DIR}/formats/stl_reader.cpp
  ${PROJECT_SOURCE_DIR}/formats/vertex_welding.cpp
)
target_compile_options(ergc_fuzz_mesh_readers PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_libraries(ergc_fuzz_mesh_readers PRIVATE ergc_options nlohmann_json::nlohmann_json
                      ZLIB::ZLIB CGAL::CGAL)
foreach(format obj off ply stl glb gltf)
  add_executable(mesh_${format}_fuzz mesh_reader_fuzz.cpp)
  target_compile_definitions(mesh_${format}_fuzz PRIVATE ERGC_FUZZ_EXT=".${format}")
  target_compile_options(mesh_${format}_fuzz PRIVATE ${ergc_fuzz_flags})
  target_link_options(mesh_${format}_fuzz PRIVATE ${ergc_fuzz_flags})
  # Draco's GLB translation unit, like its point stream, is linked uninstrumented.
  target_link_libraries(mesh_${format}_fuzz PRIVATE ergc_options ergc_fuzz_mesh_readers
                        ergc_draco_glb ZLIB::ZLIB)
endforeach()

# Polygon triangulation on its own: ear clipping and, past its bound, the
# constrained Delaunay triangulation, with arbitrary (degenerate) corners.
add_executable(polygon_triangulation_fuzz polygon_triangulation_fuzz.cpp
               ${PROJECT_SOURCE_DIR}/formats/polygon_triangulation.cpp)
target_compile_options(polygon_triangulation_fuzz PRIVATE ${ergc_fuzz_flags})
target_link_options(polygon_triangulation_fuzz PRIVATE ${ergc_fuzz_flags})
target_link_libraries(polygon_triangulation_fuzz PRIVATE ergc_options CGAL::CGAL)
