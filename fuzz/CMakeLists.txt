# libFuzzer targets (configure with CXX=clang++ and -DERGC_FUZZ=ON). In such a
# build the libraries they reach are compiled with coverage instrumentation
# (ergc_fuzz_coverage, top-level CMakeLists.txt), so the targets link the
# libraries as any program does.
set(ergc_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)

# erg_reader_fuzz: the reader as shipped. erg_payload_fuzz: checksums ignored
# (ERGC_FUZZ_SKIP_CRC, compiled into its own copy of the container), so that
# mutations reach the section parsers instead of stopping at the CRC.
get_target_property(ergc_container_sources ergc_container SOURCES)
list(TRANSFORM ergc_container_sources PREPEND ${PROJECT_SOURCE_DIR}/container/)
foreach(target erg_reader_fuzz erg_payload_fuzz)
  add_executable(${target} erg_reader_fuzz.cpp)
  target_compile_options(${target} PRIVATE ${ergc_fuzz_flags})
  target_link_options(${target} PRIVATE ${ergc_fuzz_flags})
endforeach()
target_link_libraries(erg_reader_fuzz PRIVATE ergc::container)
target_sources(erg_payload_fuzz PRIVATE ${ergc_container_sources})
target_compile_definitions(erg_payload_fuzz PRIVATE ERGC_FUZZ_SKIP_CRC)
target_link_libraries(erg_payload_fuzz PRIVATE ergc::core ergc_draco_points ZLIB::ZLIB)

# The mesh readers through the public API, one target per format.
foreach(format obj off ply stl glb gltf)
  add_executable(mesh_${format}_fuzz mesh_reader_fuzz.cpp)
  target_compile_definitions(mesh_${format}_fuzz PRIVATE ERGC_FUZZ_EXT=".${format}")
  target_compile_options(mesh_${format}_fuzz PRIVATE ${ergc_fuzz_flags})
  target_link_options(mesh_${format}_fuzz PRIVATE ${ergc_fuzz_flags})
  # The readers themselves: ergc::read_mesh_from_memory forwards to them, and
  # linking ergc::api would compile every module (CGAL's among them) under
  # the fuzzer's instrumentation, a quarter of an hour more on 2 cores.
  target_link_libraries(mesh_${format}_fuzz PRIVATE ergc::formats)
  if(format STREQUAL "glb" OR format STREQUAL "gltf")
    target_compile_definitions(mesh_${format}_fuzz PRIVATE ERGC_FUZZ_GLTF)
  endif()
endforeach()

# Polygon triangulation on its own: ear clipping and, past its bound, the
# constrained Delaunay triangulation, with arbitrary (degenerate) corners.
add_executable(polygon_triangulation_fuzz polygon_triangulation_fuzz.cpp)
target_compile_options(polygon_triangulation_fuzz PRIVATE ${ergc_fuzz_flags})
target_link_options(polygon_triangulation_fuzz PRIVATE ${ergc_fuzz_flags})
target_link_libraries(polygon_triangulation_fuzz PRIVATE ergc::formats)
